// Brown-Conrady distortion of normalised image coordinates, with analytic Jacobians.
//
// Normalised coordinates are dimensionless: (x, y) = (X / Z, Y / Z) of a point in `cam` (x right,
// y down, z along the optical axis). The distortion is the one of camera.h (OpenCV order
// k1, k2, p1, p2, k3):
//   r2 = x^2 + y^2,  radial = 1 + k1 r2 + k2 r2^2 + k3 r2^3
//   x_d = x radial + 2 p1 x y + p2 (r2 + 2 x^2)
//   y_d = y radial + p1 (r2 + 2 y^2) + 2 p2 x y
#pragma once

#include <Eigen/Core>

#include "calib/camera/camera.h"

namespace boresight {

// Number and order of the distortion coefficients in the Jacobian below: k1, k2, p1, p2, k3
// (IntrinsicIndex kK1 .. kK3).
inline constexpr int kNumDistortionCoefficients = kNumIntrinsics - kK1;

// Distorted normalised coordinates of `normalized` (identical arithmetic to DistortNormalized in
// camera.h). When given, fills d_distorted_d_normalized (2x2) and d_distorted_d_coefficients
// (2x5, columns k1, k2, p1, p2, k3).
Eigen::Vector2d DistortNormalizedPoint(
    const CameraIntrinsics& intrinsics, const Eigen::Vector2d& normalized,
    Eigen::Matrix2d* d_distorted_d_normalized = nullptr,
    Eigen::Matrix<double, 2, kNumDistortionCoefficients>* d_distorted_d_coefficients = nullptr);

}  // namespace boresight
