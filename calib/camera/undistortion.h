// Inverse of the camera model: from a pixel back to normalised coordinates, rays and
// distortion-free pixels.
//
// Pixels per camera.h (centre of the top-left pixel at (0, 0)). Normalised coordinates are
// dimensionless, (x, y) = (X / Z, Y / Z) in `cam` (x right, y down, z along the optical axis).
//
// Method: the pixel gives the distorted normalised point
//   x_d = (u - cx) / fx,  y_d = (v - cy) / fy
// and Newton's method solves distort(x, y) = (x_d, y_d), starting from (x_d, y_d), with the
// analytic 2x2 Jacobian of the distortion and a step-halving line search. The solution is
// accepted when |distort(x, y) - (x_d, y_d)| <= max_residual and the Jacobian there has a
// positive determinant (the distortion is locally one-to-one, i.e. the point lies inside the
// radius where a strong radial distortion folds back on itself); one final Newton step then
// brings the solution to rounding level (about 1e-16 for realistic distortion).
#pragma once

#include <optional>

#include <Eigen/Core>

#include "calib/camera/camera.h"

namespace boresight {

struct UndistortionOptions {
  // Newton steps before the pixel is reported as not converged.
  int max_iterations = 50;
  // Accepted residual |distort(x) - x_d| in normalised units (dimensionless).
  double max_residual = 1e-13;
};

// Throws std::invalid_argument when max_iterations < 1 or max_residual is not positive and finite.
void ValidateUndistortionOptions(const UndistortionOptions& options);

// Undistorted normalised coordinates (X / Z, Y / Z) of the ray seen at pixel_px, or nullopt when
// Newton's method does not converge (no preimage, or beyond the fold of the distortion).
// Throws std::invalid_argument for invalid options.
std::optional<Eigen::Vector2d> UndistortToNormalized(const CameraIntrinsics& intrinsics,
                                                     const Eigen::Vector2d& pixel_px,
                                                     const UndistortionOptions& options = {});

// Unit direction in `cam` (z > 0) of the ray seen at pixel_px, or nullopt as above.
std::optional<Eigen::Vector3d> RayInCamFromPixel(const CameraIntrinsics& intrinsics,
                                                 const Eigen::Vector2d& pixel_px,
                                                 const UndistortionOptions& options = {});

// The pixel at which the same camera with zero distortion (same fx, fy, cx, cy) would see the ray
// of pixel_px, or nullopt as above.
std::optional<Eigen::Vector2d> UndistortPixel(const CameraIntrinsics& intrinsics,
                                              const Eigen::Vector2d& pixel_px,
                                              const UndistortionOptions& options = {});

}  // namespace boresight
