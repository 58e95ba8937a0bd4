#include "calib/camera/distortion.h"

namespace boresight {

Eigen::Vector2d DistortNormalizedPoint(
    const CameraIntrinsics& intrinsics, const Eigen::Vector2d& normalized,
    Eigen::Matrix2d* d_distorted_d_normalized,
    Eigen::Matrix<double, 2, kNumDistortionCoefficients>* d_distorted_d_coefficients) {
  const auto params = intrinsics.ToParams();
  const double x = normalized.x();
  const double y = normalized.y();
  Eigen::Vector2d distorted;
  DistortNormalized(params.data(), x, y, &distorted.x(), &distorted.y());

  const double k1 = intrinsics.k1;
  const double k2 = intrinsics.k2;
  const double k3 = intrinsics.k3;
  const double p1 = intrinsics.p1;
  const double p2 = intrinsics.p2;
  const double r2 = x * x + y * y;
  if (d_distorted_d_normalized != nullptr) {
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    // d(radial)/d(r2); d(r2)/dx = 2 x, d(r2)/dy = 2 y.
    const double d_radial_d_r2 = k1 + r2 * (2.0 * k2 + 3.0 * r2 * k3);
    Eigen::Matrix2d& jacobian = *d_distorted_d_normalized;
    jacobian(0, 0) = radial + 2.0 * x * x * d_radial_d_r2 + 2.0 * p1 * y + 6.0 * p2 * x;
    jacobian(0, 1) = 2.0 * x * y * d_radial_d_r2 + 2.0 * p1 * x + 2.0 * p2 * y;
    jacobian(1, 0) = jacobian(0, 1);
    jacobian(1, 1) = radial + 2.0 * y * y * d_radial_d_r2 + 6.0 * p1 * y + 2.0 * p2 * x;
  }
  if (d_distorted_d_coefficients != nullptr) {
    const double r4 = r2 * r2;
    const double r6 = r4 * r2;
    Eigen::Matrix<double, 2, kNumDistortionCoefficients>& jacobian = *d_distorted_d_coefficients;
    jacobian.col(0) << x * r2, y * r2;  // column k - kK1 for each coefficient k
    jacobian.col(kK2 - kK1) << x * r4, y * r4;
    jacobian.col(kP1 - kK1) << 2.0 * x * y, r2 + 2.0 * y * y;
    jacobian.col(kP2 - kK1) << r2 + 2.0 * x * x, 2.0 * x * y;
    jacobian.col(kK3 - kK1) << x * r6, y * r6;
  }
  return distorted;
}

}  // namespace boresight
