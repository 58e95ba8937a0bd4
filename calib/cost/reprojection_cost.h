// Ceres cost functors for the reprojection of a world point into a camera.
//
// Parameter blocks (all doubles):
//   world_from_cam_rotation[4]  unit quaternion of world_from_cam, Eigen order (x, y, z, w),
//                               with ceres::EigenQuaternionManifold
//   cam_in_world_m[3]           perspective centre of the camera in the world frame, metres
//   point_in_world_m[3]         the observed point in the world frame, metres (bundle only)
//   camera[9]                   BundleCameraBlock below (bundle only)
// Residual (2): sqrt_information * (projected_px - observed_px), dimensionless (in sigmas), where
// sqrt_information is the upper Cholesky factor of the observation's inverse 2x2 covariance
// (px^-1).
#pragma once

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Core>

#include "calib/camera/camera.h"

namespace boresight {

// The camera as the bundle adjustment estimates it: a single focal length and an aspect ratio so
// that "focal length" can be freed while fy/fx stays fixed.
enum BundleCameraIndex : int {
  kBundleFocal = 0,   // fx_px
  kBundleAspect = 1,  // fy_px / fx_px
  kBundleCx = 2,
  kBundleCy = 3,
  kBundleK1 = 4,
  kBundleK2 = 5,
  kBundleP1 = 6,
  kBundleP2 = 7,
  kBundleK3 = 8,
  kBundleCameraSize = 9,
};

// Projects point_in_world_m through (world_from_cam, cam_in_world_m) with intrinsics in
// IntrinsicIndex order. Returns false for points behind the camera.
template <typename T>
bool ProjectWorldPoint(const T* world_from_cam_rotation, const T* cam_in_world_m,
                       const T* point_in_world_m, const T* intrinsics, T* pixel_px) {
  // cam_from_world rotation = conjugate of world_from_cam.
  const Eigen::Map<const Eigen::Quaternion<T>> world_from_cam(world_from_cam_rotation);
  const Eigen::Matrix<T, 3, 1> offset_in_world(point_in_world_m[0] - cam_in_world_m[0],
                                               point_in_world_m[1] - cam_in_world_m[1],
                                               point_in_world_m[2] - cam_in_world_m[2]);
  const Eigen::Matrix<T, 3, 1> point_in_cam = world_from_cam.conjugate() * offset_in_world;
  return ProjectPointInCam(intrinsics, point_in_cam.data(), pixel_px);
}

// Intrinsics in IntrinsicIndex order from a BundleCameraBlock.
template <typename T>
void IntrinsicsFromBundleCamera(const T* camera, T* intrinsics) {
  intrinsics[kFx] = camera[kBundleFocal];
  intrinsics[kFy] = camera[kBundleFocal] * camera[kBundleAspect];
  intrinsics[kCx] = camera[kBundleCx];
  intrinsics[kCy] = camera[kBundleCy];
  intrinsics[kK1] = camera[kBundleK1];
  intrinsics[kK2] = camera[kBundleK2];
  intrinsics[kP1] = camera[kBundleP1];
  intrinsics[kP2] = camera[kBundleP2];
  intrinsics[kK3] = camera[kBundleK3];
}

// Residual that sends points behind the camera far away without breaking the solver.
inline constexpr double kBehindCameraResidual = 1e6;

}  // namespace boresight
