// Covariance of a camera pose and its propagation to angles.
//
// A pose covariance is the 6x6 covariance of [rotation error, position error] where
//   world_from_cam_true = Exp(rotation_error_in_world_rad) * world_from_cam_estimated
//   cam_in_world_true_m = cam_in_world_estimated_m + position_error_in_world_m
// i.e. the rotation error is a rotation vector (radians) expressed in the world frame.
#pragma once

#include <Eigen/Core>

#include "calib/geometry/rigid3.h"
#include "calib/geometry/rotation.h"

namespace boresight {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// Jacobian (3x3) of (omega, phi, kappa) of world_from_cam_photo with respect to the world-frame
// rotation error above, by central differences. Radians per radian.
Eigen::Matrix3d OmegaPhiKappaJacobian(const Eigen::Quaterniond& world_from_cam);

// 1-sigma of (omega, phi, kappa), radians, from the 3x3 rotation block of a pose covariance.
Eigen::Vector3d OmegaPhiKappaSigmaRad(const Eigen::Quaterniond& world_from_cam,
                                      const Eigen::Matrix3d& rotation_covariance_rad2);

// 1-sigma of (yaw, pitch, roll), radians, of ned_from_body (rotation.h convention) from the 3x3
// covariance of its attitude error, a rotation vector in NED applied on the left:
// ned_from_body_true = Exp(error_in_ned) * ned_from_body. By central differences; near
// pitch = +-90 deg yaw and roll are not separable and their sigmas grow without bound.
Eigen::Vector3d YawPitchRollSigmaRad(const Eigen::Quaterniond& ned_from_body,
                                     const Eigen::Matrix3d& attitude_covariance_in_ned_rad2);

// The pose error of `estimated` relative to `truth` in the convention above: [rotation, position].
Vector6d PoseError(const Rigid3d& world_from_cam_truth, const Rigid3d& world_from_cam_estimated);

// Square of the Mahalanobis norm e^T C^-1 e; NaN when the covariance is not positive definite.
double MahalanobisSquared(const Vector6d& error, const Matrix6d& covariance);

}  // namespace boresight
