#include "calib/estimate/pose_covariance.h"

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "calib/geometry/angles.h"

namespace boresight {

namespace {

// Jacobian of three angles (wrapped differences) with respect to a left rotation error of
// `rotation`, by central differences.
template <typename Angles>
Eigen::Matrix3d AngleJacobian(const Eigen::Quaterniond& rotation, Angles angles_of) {
  constexpr double kStepRad = 1e-6;
  Eigen::Matrix3d jacobian;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d step = Eigen::Vector3d::Unit(i) * kStepRad;
    const Eigen::Vector3d difference = angles_of(QuaternionFromRotationVector(step) * rotation) -
                                       angles_of(QuaternionFromRotationVector(-step) * rotation);
    for (int k = 0; k < 3; ++k) jacobian(k, i) = WrapToPiRad(difference[k]) / (2.0 * kStepRad);
  }
  return jacobian;
}

Eigen::Vector3d PropagatedSigma(const Eigen::Matrix3d& jacobian,
                                const Eigen::Matrix3d& covariance) {
  return (jacobian * covariance * jacobian.transpose()).diagonal().cwiseMax(0.0).cwiseSqrt();
}

}  // namespace

Eigen::Matrix3d OmegaPhiKappaJacobian(const Eigen::Quaterniond& world_from_cam) {
  const Eigen::Matrix3d cam_photo_from_cam = CamPhotoFromCam();
  return AngleJacobian(world_from_cam, [&](const Eigen::Quaterniond& q) -> Eigen::Vector3d {
    const OmegaPhiKappa opk =
        OmegaPhiKappaFromWorldFromCamPhoto(q.toRotationMatrix() * cam_photo_from_cam.transpose());
    return {opk.omega_rad, opk.phi_rad, opk.kappa_rad};
  });
}

Eigen::Vector3d YawPitchRollSigmaRad(const Eigen::Quaterniond& ned_from_body,
                                     const Eigen::Matrix3d& attitude_covariance_in_ned_rad2) {
  const Eigen::Matrix3d jacobian =
      AngleJacobian(ned_from_body, [](const Eigen::Quaterniond& q) -> Eigen::Vector3d {
        const YawPitchRoll ypr = YawPitchRollFromNedFromBody(q.toRotationMatrix());
        return {ypr.yaw_rad, ypr.pitch_rad, ypr.roll_rad};
      });
  return PropagatedSigma(jacobian, attitude_covariance_in_ned_rad2);
}

Eigen::Vector3d OmegaPhiKappaSigmaRad(const Eigen::Quaterniond& world_from_cam,
                                      const Eigen::Matrix3d& rotation_covariance_rad2) {
  return PropagatedSigma(OmegaPhiKappaJacobian(world_from_cam), rotation_covariance_rad2);
}

Vector6d PoseError(const Rigid3d& world_from_cam_truth, const Rigid3d& world_from_cam_estimated) {
  Vector6d error;
  error.head<3>() = RotationVectorFromQuaternion(world_from_cam_truth.rotation *
                                                 world_from_cam_estimated.rotation.conjugate());
  error.tail<3>() = world_from_cam_truth.translation - world_from_cam_estimated.translation;
  return error;
}

double MahalanobisSquared(const Vector6d& error, const Matrix6d& covariance) {
  const Eigen::LLT<Matrix6d> llt(covariance);
  if (llt.info() != Eigen::Success) return std::numeric_limits<double>::quiet_NaN();
  return error.dot(llt.solve(error));
}

}  // namespace boresight
