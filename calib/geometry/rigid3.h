// Rigid3d: a proper rigid transform b_from_a = (rotation, translation).
//
//   x_in_b = b_from_a * x_in_a = rotation * x_in_a + translation
//
// `rotation` is a unit Hamilton quaternion (Eigen, stored x, y, z, w in memory), `translation`
// is the origin of frame a expressed in frame b, in metres. Composition follows the names:
// c_from_a = c_from_b * b_from_a. This is the project's one transform family; Sim3d adds a scale.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace boresight {

struct Rigid3d {
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Rigid3d() = default;
  Rigid3d(const Eigen::Quaterniond& rotation_in, const Eigen::Vector3d& translation_in)
      : rotation(rotation_in.normalized()), translation(translation_in) {}
  Rigid3d(const Eigen::Matrix3d& rotation_matrix, const Eigen::Vector3d& translation_in)
      : rotation(Eigen::Quaterniond(rotation_matrix).normalized()), translation(translation_in) {}

  // a_from_b from b_from_a.
  [[nodiscard]] Rigid3d Inverse() const {
    const Eigen::Quaterniond inverse_rotation = rotation.conjugate();
    return {inverse_rotation, -(inverse_rotation * translation)};
  }

  // 3x4 matrix [R | t] of b_from_a.
  [[nodiscard]] Eigen::Matrix<double, 3, 4> ToMatrix() const {
    Eigen::Matrix<double, 3, 4> matrix;
    matrix.leftCols<3>() = rotation.toRotationMatrix();
    matrix.col(3) = translation;
    return matrix;
  }

  // x_in_b from x_in_a.
  [[nodiscard]] Eigen::Vector3d operator*(const Eigen::Vector3d& x_in_a) const {
    return rotation * x_in_a + translation;
  }
};

// c_from_a = c_from_b * b_from_a.
inline Rigid3d operator*(const Rigid3d& c_from_b, const Rigid3d& b_from_a) {
  return {(c_from_b.rotation * b_from_a.rotation).normalized(),
          c_from_b.rotation * b_from_a.translation + c_from_b.translation};
}

}  // namespace boresight
