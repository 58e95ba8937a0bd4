// Sim3d: a similarity b_from_a = (scale, rotation, translation).
//
//   x_in_b = b_from_a * x_in_a = scale * (rotation * x_in_a) + translation
//
// Used to register an arbitrary-datum model (SfM) to the control frame. Units: scale is
// dimensionless (metres of b per unit of a), translation is in units of b.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "calib/geometry/rigid3.h"

namespace boresight {

struct Sim3d {
  double scale = 1.0;
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Sim3d() = default;
  Sim3d(double scale_in, const Eigen::Quaterniond& rotation_in,
        const Eigen::Vector3d& translation_in)
      : scale(scale_in), rotation(rotation_in.normalized()), translation(translation_in) {}

  [[nodiscard]] Sim3d Inverse() const {
    const Eigen::Quaterniond inverse_rotation = rotation.conjugate();
    return {1.0 / scale, inverse_rotation, -(inverse_rotation * translation) / scale};
  }

  [[nodiscard]] Eigen::Vector3d operator*(const Eigen::Vector3d& x_in_a) const {
    return scale * (rotation * x_in_a) + translation;
  }

  // Maps a camera pose world_from_cam (expressed in frame a) into frame b:
  // b_from_cam = b_from_a * a_from_cam, with the scale applied to the position only.
  [[nodiscard]] Rigid3d TransformPose(const Rigid3d& a_from_cam) const {
    return {rotation * a_from_cam.rotation, (*this) * a_from_cam.translation};
  }
};

inline Sim3d operator*(const Sim3d& c_from_b, const Sim3d& b_from_a) {
  return {c_from_b.scale * b_from_a.scale, c_from_b.rotation * b_from_a.rotation,
          c_from_b.scale * (c_from_b.rotation * b_from_a.translation) + c_from_b.translation};
}

}  // namespace boresight
