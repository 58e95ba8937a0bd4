#include "calib/camera/undistortion.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/LU>

#include "calib/camera/distortion.h"

namespace boresight {
namespace {

// Step halvings of the line search before a Newton step counts as failed.
constexpr int kMaxStepHalvings = 40;

}  // namespace

void ValidateUndistortionOptions(const UndistortionOptions& options) {
  if (options.max_iterations < 1) {
    std::ostringstream message;
    message << "UndistortionOptions.max_iterations = " << options.max_iterations
            << ": must be at least 1";
    throw std::invalid_argument(message.str());
  }
  if (!std::isfinite(options.max_residual) || !(options.max_residual > 0.0)) {
    std::ostringstream message;
    message << "UndistortionOptions.max_residual = " << options.max_residual
            << ": must be positive and finite";
    throw std::invalid_argument(message.str());
  }
}

std::optional<Eigen::Vector2d> UndistortToNormalized(const CameraIntrinsics& intrinsics,
                                                     const Eigen::Vector2d& pixel_px,
                                                     const UndistortionOptions& options) {
  ValidateUndistortionOptions(options);
  const Eigen::Vector2d target((pixel_px.x() - intrinsics.cx_px) / intrinsics.fx_px,
                               (pixel_px.y() - intrinsics.cy_px) / intrinsics.fy_px);
  if (!target.allFinite()) return std::nullopt;

  Eigen::Vector2d normalized = target;
  Eigen::Matrix2d jacobian;
  Eigen::Vector2d residual = DistortNormalizedPoint(intrinsics, normalized, &jacobian) - target;
  double residual_norm = residual.norm();
  for (int iteration = 0; iteration <= options.max_iterations; ++iteration) {
    if (!std::isfinite(residual_norm)) return std::nullopt;
    if (residual_norm <= options.max_residual) {
      if (!(jacobian.determinant() > 0.0)) return std::nullopt;
      // One more Newton step takes the quadratic convergence down to rounding; kept only when it
      // does not raise the residual.
      const Eigen::Vector2d polished = normalized - jacobian.inverse() * residual;
      if ((DistortNormalizedPoint(intrinsics, polished) - target).norm() <= residual_norm) {
        return polished;
      }
      return normalized;
    }
    if (iteration == options.max_iterations) break;
    const double determinant = jacobian.determinant();
    if (!std::isfinite(determinant) || determinant == 0.0) return std::nullopt;
    const Eigen::Vector2d step = -jacobian.inverse() * residual;

    // Step halving: accept the first step length that lowers the residual.
    double step_length = 1.0;
    bool improved = false;
    for (int halving = 0; halving <= kMaxStepHalvings; ++halving) {
      const Eigen::Vector2d candidate = normalized + step_length * step;
      Eigen::Matrix2d candidate_jacobian;
      const Eigen::Vector2d candidate_residual =
          DistortNormalizedPoint(intrinsics, candidate, &candidate_jacobian) - target;
      const double candidate_norm = candidate_residual.norm();
      if (candidate_norm < residual_norm) {
        normalized = candidate;
        jacobian = candidate_jacobian;
        residual = candidate_residual;
        residual_norm = candidate_norm;
        improved = true;
        break;
      }
      step_length *= 0.5;
    }
    if (!improved) return std::nullopt;
  }
  return std::nullopt;
}

std::optional<Eigen::Vector3d> RayInCamFromPixel(const CameraIntrinsics& intrinsics,
                                                 const Eigen::Vector2d& pixel_px,
                                                 const UndistortionOptions& options) {
  const std::optional<Eigen::Vector2d> normalized =
      UndistortToNormalized(intrinsics, pixel_px, options);
  if (!normalized) return std::nullopt;
  return Eigen::Vector3d(normalized->x(), normalized->y(), 1.0).normalized();
}

std::optional<Eigen::Vector2d> UndistortPixel(const CameraIntrinsics& intrinsics,
                                              const Eigen::Vector2d& pixel_px,
                                              const UndistortionOptions& options) {
  const std::optional<Eigen::Vector2d> normalized =
      UndistortToNormalized(intrinsics, pixel_px, options);
  if (!normalized) return std::nullopt;
  return Eigen::Vector2d(intrinsics.fx_px * normalized->x() + intrinsics.cx_px,
                         intrinsics.fy_px * normalized->y() + intrinsics.cy_px);
}

}  // namespace boresight
