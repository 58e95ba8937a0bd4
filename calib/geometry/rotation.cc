#include "calib/geometry/rotation.h"

#include <algorithm>
#include <cmath>

#include "calib/geometry/angles.h"

namespace boresight {
namespace {

// Below this |cos(middle angle)| the first and last axes coincide (gimbal lock).
constexpr double kGimbalLockCos = 1e-12;

}  // namespace

Eigen::Matrix3d RotX(double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
}
Eigen::Matrix3d RotY(double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
Eigen::Matrix3d RotZ(double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Eigen::Matrix3d NedFromBody(const YawPitchRoll& angles) {
  return RotZ(angles.yaw_rad) * RotY(angles.pitch_rad) * RotX(angles.roll_rad);
}

YawPitchRoll YawPitchRollFromNedFromBody(const Eigen::Matrix3d& r) {
  // r = Rz(y) Ry(p) Rx(r): r(2,0) = -sin p, r(2,1) = cos p sin r, r(2,2) = cos p cos r,
  // r(1,0) = sin y cos p, r(0,0) = cos y cos p.
  YawPitchRoll angles;
  angles.pitch_rad = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double cos_pitch = std::hypot(r(0, 0), r(1, 0));
  if (cos_pitch > kGimbalLockCos) {
    angles.roll_rad = std::atan2(r(2, 1), r(2, 2));
    angles.yaw_rad = std::atan2(r(1, 0), r(0, 0));
  } else {
    // Roll and yaw rotate about the same axis: put it all in yaw. With roll = 0,
    // r(0,1) = -sin y and r(1,1) = cos y.
    angles.roll_rad = 0.0;
    angles.yaw_rad = std::atan2(-r(0, 1), r(1, 1));
  }
  angles.yaw_rad = WrapTo2PiRad(angles.yaw_rad);
  angles.roll_rad = WrapToPiRad(angles.roll_rad);
  return angles;
}

Eigen::Matrix3d WorldFromCamPhoto(const OmegaPhiKappa& angles) {
  return RotX(angles.omega_rad) * RotY(angles.phi_rad) * RotZ(angles.kappa_rad);
}

OmegaPhiKappa OmegaPhiKappaFromWorldFromCamPhoto(const Eigen::Matrix3d& r) {
  // r = Rx(o) Ry(p) Rz(k): r(0,2) = sin p, r(1,2) = -sin o cos p, r(2,2) = cos o cos p,
  // r(0,1) = -cos p sin k, r(0,0) = cos p cos k.
  OmegaPhiKappa angles;
  angles.phi_rad = std::asin(std::clamp(r(0, 2), -1.0, 1.0));
  const double cos_phi = std::hypot(r(1, 2), r(2, 2));
  if (cos_phi > kGimbalLockCos) {
    angles.omega_rad = std::atan2(-r(1, 2), r(2, 2));
    angles.kappa_rad = std::atan2(-r(0, 1), r(0, 0));
  } else {
    // Omega and kappa rotate about the same axis: put it all in kappa. With omega = 0,
    // r(1,0) = sin k and r(1,1) = cos k.
    angles.omega_rad = 0.0;
    angles.kappa_rad = std::atan2(r(1, 0), r(1, 1));
  }
  angles.omega_rad = WrapToPiRad(angles.omega_rad);
  angles.kappa_rad = WrapToPiRad(angles.kappa_rad);
  return angles;
}

Eigen::Matrix3d CamPhotoFromCam() { return Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal(); }

Eigen::Matrix3d EnuFromNed() {
  Eigen::Matrix3d enu_from_ned;
  enu_from_ned << 0, 1, 0,  //
      1, 0, 0,              //
      0, 0, -1;
  return enu_from_ned;
}

Eigen::Vector3d RotationVectorFromQuaternion(const Eigen::Quaterniond& rotation) {
  Eigen::Quaterniond q = rotation.normalized();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // the short way round: angle in [0, pi]
  const double sin_half = q.vec().norm();
  const double angle_rad = 2.0 * std::atan2(sin_half, q.w());
  if (sin_half < 1e-12) return 2.0 * q.vec();  // first order near identity
  return q.vec() * (angle_rad / sin_half);
}

Eigen::Quaterniond QuaternionFromRotationVector(const Eigen::Vector3d& rotation_vector_rad) {
  const double angle_rad = rotation_vector_rad.norm();
  if (angle_rad < 1e-12) {
    Eigen::Quaterniond q(1.0, 0.5 * rotation_vector_rad.x(), 0.5 * rotation_vector_rad.y(),
                         0.5 * rotation_vector_rad.z());
    return q.normalized();
  }
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle_rad, rotation_vector_rad / angle_rad));
}

double GeodesicAngleRad(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return RotationVectorFromQuaternion(a.conjugate() * b).norm();
}

bool IsRotationMatrix(const Eigen::Matrix3d& matrix, double tolerance) {
  return (matrix.transpose() * matrix - Eigen::Matrix3d::Identity()).norm() < tolerance &&
         std::abs(matrix.determinant() - 1.0) < tolerance;
}

}  // namespace boresight
