// ResectionCost: one image observation of a fixed control point, for a single camera pose.
//
// Parameter blocks: world_from_cam_rotation[4] (Eigen quaternion x, y, z, w) and
// cam_in_world_m[3] (see reprojection_cost.h). The point and the intrinsics are constants.
// Residual (2, in sigmas): sqrt_information * (projected_px - observed_px).
#pragma once

#include <array>

#include "calib/cost/reprojection_cost.h"

namespace boresight {

struct ResectionCost {
  ResectionCost(const Eigen::Vector2d& observed_px, const Eigen::Vector3d& point_in_world_m,
                const std::array<double, kNumIntrinsics>& intrinsics,
                const Eigen::Matrix2d& sqrt_information)
      : observed_px(observed_px),
        point_in_world_m(point_in_world_m),
        intrinsics(intrinsics),
        sqrt_information(sqrt_information) {}

  template <typename T>
  bool operator()(const T* world_from_cam_rotation, const T* cam_in_world_m, T* residual) const {
    const T point[3] = {T(point_in_world_m.x()), T(point_in_world_m.y()), T(point_in_world_m.z())};
    T params[kNumIntrinsics];
    for (int i = 0; i < kNumIntrinsics; ++i) params[i] = T(intrinsics[i]);
    T pixel_px[2];
    if (!ProjectWorldPoint(world_from_cam_rotation, cam_in_world_m, point, params, pixel_px)) {
      residual[0] = T(kBehindCameraResidual);
      residual[1] = T(kBehindCameraResidual);
      return true;
    }
    const T du = pixel_px[0] - T(observed_px.x());
    const T dv = pixel_px[1] - T(observed_px.y());
    residual[0] = T(sqrt_information(0, 0)) * du + T(sqrt_information(0, 1)) * dv;
    residual[1] = T(sqrt_information(1, 0)) * du + T(sqrt_information(1, 1)) * dv;
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector2d& observed_px,
                                     const Eigen::Vector3d& point_in_world_m,
                                     const std::array<double, kNumIntrinsics>& intrinsics,
                                     const Eigen::Matrix2d& sqrt_information) {
    return new ceres::AutoDiffCostFunction<ResectionCost, 2, 4, 3>(
        new ResectionCost(observed_px, point_in_world_m, intrinsics, sqrt_information));
  }

  Eigen::Vector2d observed_px;
  Eigen::Vector3d point_in_world_m;
  std::array<double, kNumIntrinsics> intrinsics;
  Eigen::Matrix2d sqrt_information;
};

}  // namespace boresight
