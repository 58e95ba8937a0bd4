// BundleReprojectionCost: one image observation in the bundle adjustment.
//
// Parameter blocks: world_from_cam_rotation[4] (Eigen quaternion x, y, z, w), cam_in_world_m[3],
// point_in_world_m[3], camera[9] (BundleCameraBlock of reprojection_cost.h).
// Residual (2, in sigmas): (projected_px - observed_px) / sigma_px.
#pragma once

#include "calib/cost/reprojection_cost.h"

namespace boresight {

struct BundleReprojectionCost {
  BundleReprojectionCost(const Eigen::Vector2d& observed_px, double sigma_px)
      : observed_px(observed_px), inverse_sigma_px(1.0 / sigma_px) {}

  template <typename T>
  bool operator()(const T* world_from_cam_rotation, const T* cam_in_world_m,
                  const T* point_in_world_m, const T* camera, T* residual) const {
    T intrinsics[kNumIntrinsics];
    IntrinsicsFromBundleCamera(camera, intrinsics);
    T pixel_px[2];
    if (!ProjectWorldPoint(world_from_cam_rotation, cam_in_world_m, point_in_world_m, intrinsics,
                           pixel_px)) {
      residual[0] = T(kBehindCameraResidual);
      residual[1] = T(kBehindCameraResidual);
      return true;
    }
    residual[0] = (pixel_px[0] - T(observed_px.x())) * T(inverse_sigma_px);
    residual[1] = (pixel_px[1] - T(observed_px.y())) * T(inverse_sigma_px);
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector2d& observed_px, double sigma_px) {
    return new ceres::AutoDiffCostFunction<BundleReprojectionCost, 2, 4, 3, 3, kBundleCameraSize>(
        new BundleReprojectionCost(observed_px, sigma_px));
  }

  Eigen::Vector2d observed_px;
  double inverse_sigma_px;
};

// PointPriorCost: a surveyed control point as a weighted observation of its own coordinates.
// Parameter block: point_in_world_m[3]. Residual (3, in sigmas): (point - surveyed) / sigma per
// axis.
struct PointPriorCost {
  PointPriorCost(const Eigen::Vector3d& surveyed_in_world_m, const Eigen::Vector3d& sigma_m)
      : surveyed_in_world_m(surveyed_in_world_m), inverse_sigma_m(sigma_m.cwiseInverse()) {}

  template <typename T>
  bool operator()(const T* point_in_world_m, T* residual) const {
    for (int i = 0; i < 3; ++i) {
      residual[i] = (point_in_world_m[i] - T(surveyed_in_world_m[i])) * T(inverse_sigma_m[i]);
    }
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector3d& surveyed_in_world_m,
                                     const Eigen::Vector3d& sigma_m) {
    return new ceres::AutoDiffCostFunction<PointPriorCost, 3, 3>(
        new PointPriorCost(surveyed_in_world_m, sigma_m));
  }

  Eigen::Vector3d surveyed_in_world_m;
  Eigen::Vector3d inverse_sigma_m;
};

}  // namespace boresight
