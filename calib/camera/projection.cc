#include "calib/camera/projection.h"

#include "calib/camera/distortion.h"

namespace boresight {

std::optional<Eigen::Vector2d> ProjectToPixel(const CameraIntrinsics& intrinsics,
                                              const Eigen::Vector3d& point_in_cam) {
  const auto params = intrinsics.ToParams();
  Eigen::Vector2d pixel_px;
  if (!ProjectPointInCam(params.data(), point_in_cam.data(), pixel_px.data())) return std::nullopt;
  return pixel_px;
}

std::optional<PixelWithJacobians> ProjectToPixelWithJacobians(const CameraIntrinsics& intrinsics,
                                                              const Eigen::Vector3d& point_in_cam) {
  const std::optional<Eigen::Vector2d> pixel_px = ProjectToPixel(intrinsics, point_in_cam);
  if (!pixel_px) return std::nullopt;

  const double inverse_z = 1.0 / point_in_cam.z();
  const Eigen::Vector2d normalized(point_in_cam.x() * inverse_z, point_in_cam.y() * inverse_z);
  Eigen::Matrix2d d_distorted_d_normalized;
  Eigen::Matrix<double, 2, kNumDistortionCoefficients> d_distorted_d_coefficients;
  const Eigen::Vector2d distorted = DistortNormalizedPoint(
      intrinsics, normalized, &d_distorted_d_normalized, &d_distorted_d_coefficients);

  PixelWithJacobians result;
  result.pixel_px = *pixel_px;

  // d(normalized) / d(point_in_cam) = [1/Z 0 -x/Z; 0 1/Z -y/Z].
  Eigen::Matrix<double, 2, 3> d_normalized_d_point;
  d_normalized_d_point << inverse_z, 0.0, -normalized.x() * inverse_z,  //
      0.0, inverse_z, -normalized.y() * inverse_z;
  const Eigen::Vector2d focal_px(intrinsics.fx_px, intrinsics.fy_px);
  result.d_pixel_d_point_in_cam =
      focal_px.asDiagonal() * (d_distorted_d_normalized * d_normalized_d_point);

  // u = fx x_d + cx, v = fy y_d + cy.
  Eigen::Matrix<double, 2, kNumIntrinsics>& d_intrinsics = result.d_pixel_d_intrinsics;
  d_intrinsics.setZero();
  d_intrinsics(0, kFx) = distorted.x();
  d_intrinsics(1, kFy) = distorted.y();
  d_intrinsics(0, kCx) = 1.0;
  d_intrinsics(1, kCy) = 1.0;
  d_intrinsics.rightCols<kNumDistortionCoefficients>() =
      focal_px.asDiagonal() * d_distorted_d_coefficients;
  return result;
}

}  // namespace boresight
