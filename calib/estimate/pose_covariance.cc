#include "calib/estimate/pose_covariance.h"

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "calib/geometry/angles.h"

namespace boresight {

Eigen::Matrix3d OmegaPhiKappaJacobian(const Eigen::Quaterniond& world_from_cam) {
  constexpr double kStepRad = 1e-6;
  const Eigen::Matrix3d cam_photo_from_cam = CamPhotoFromCam();
  const auto opk_of = [&](const Eigen::Vector3d& rotation_error_rad) {
    const Eigen::Matrix3d world_from_cam_photo =
        (QuaternionFromRotationVector(rotation_error_rad) * world_from_cam).toRotationMatrix() *
        cam_photo_from_cam.transpose();
    const OmegaPhiKappa opk = OmegaPhiKappaFromWorldFromCamPhoto(world_from_cam_photo);
    return Eigen::Vector3d(opk.omega_rad, opk.phi_rad, opk.kappa_rad);
  };
  Eigen::Matrix3d jacobian;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d step = Eigen::Vector3d::Unit(i) * kStepRad;
    const Eigen::Vector3d difference = opk_of(step) - opk_of(-step);
    for (int k = 0; k < 3; ++k) jacobian(k, i) = WrapToPiRad(difference[k]) / (2.0 * kStepRad);
  }
  return jacobian;
}

Eigen::Vector3d OmegaPhiKappaSigmaRad(const Eigen::Quaterniond& world_from_cam,
                                      const Eigen::Matrix3d& rotation_covariance_rad2) {
  const Eigen::Matrix3d jacobian = OmegaPhiKappaJacobian(world_from_cam);
  const Eigen::Matrix3d covariance = jacobian * rotation_covariance_rad2 * jacobian.transpose();
  return covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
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
