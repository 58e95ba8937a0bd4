// Projection of points in `cam` to pixels, with analytic Jacobians.
//
// Frame `cam` (OpenCV/COLMAP): x right, y down, z along the optical axis into the scene; the point
// may be in any length unit (only ratios matter). Pixels per camera.h: the centre of the top-left
// pixel is (0, 0). The model is camera.h's ProjectPointInCam (pinhole + Brown-Conrady).
#pragma once

#include <optional>

#include <Eigen/Core>

#include "calib/camera/camera.h"

namespace boresight {

// Pixel of point_in_cam, or nullopt when the point is not in front of the camera (Z <= 0).
// Same arithmetic as ProjectPointInCam.
std::optional<Eigen::Vector2d> ProjectToPixel(const CameraIntrinsics& intrinsics,
                                              const Eigen::Vector3d& point_in_cam);

struct PixelWithJacobians {
  Eigen::Vector2d pixel_px = Eigen::Vector2d::Zero();
  // d(pixel_px) / d(point_in_cam): px per unit of the point's coordinates.
  Eigen::Matrix<double, 2, 3> d_pixel_d_point_in_cam = Eigen::Matrix<double, 2, 3>::Zero();
  // d(pixel_px) / d(intrinsics), columns in IntrinsicIndex order (fx, fy, cx, cy, k1 .. k3).
  Eigen::Matrix<double, 2, kNumIntrinsics> d_pixel_d_intrinsics =
      Eigen::Matrix<double, 2, kNumIntrinsics>::Zero();
};

// Pixel and analytic Jacobians of point_in_cam, or nullopt when Z <= 0.
std::optional<PixelWithJacobians> ProjectToPixelWithJacobians(const CameraIntrinsics& intrinsics,
                                                              const Eigen::Vector3d& point_in_cam);

}  // namespace boresight
