// The pose covariance convention and its propagation to omega/phi/kappa, checked by Monte Carlo.
#include "calib/estimate/pose_covariance.h"

#include <random>

#include <gtest/gtest.h>

#include "calib/geometry/angles.h"

namespace boresight {
namespace {

TEST(PoseCovarianceTest, PoseErrorIsAWorldFrameRotationVectorAndAPositionDifference) {
  const Rigid3d truth(
      Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized())),
      Eigen::Vector3d(1, 2, 3));
  const Eigen::Vector3d rotation_error(0.01, -0.02, 0.005);
  const Rigid3d estimate(QuaternionFromRotationVector(rotation_error).conjugate() * truth.rotation,
                         truth.translation - Eigen::Vector3d(0.1, 0.2, 0.3));
  const Vector6d e = PoseError(truth, estimate);
  EXPECT_TRUE(e.head<3>().isApprox(rotation_error, 1e-12));
  EXPECT_TRUE(e.tail<3>().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3), 1e-12));
}

TEST(PoseCovarianceTest, OmegaPhiKappaSigmaMatchesMonteCarlo) {
  const Eigen::Quaterniond world_from_cam(
      Eigen::AngleAxisd(1.2, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()));
  Eigen::Matrix3d covariance;
  covariance << 4e-6, 1e-6, 0, 1e-6, 9e-6, -2e-6, 0, -2e-6, 1e-6;
  const Eigen::Vector3d sigma = OmegaPhiKappaSigmaRad(world_from_cam, covariance);
  const Eigen::Matrix3d lower = covariance.llt().matrixL();
  std::mt19937 rng(77);
  std::normal_distribution<double> normal;
  const auto opk = [](const Eigen::Quaterniond& q) {
    const OmegaPhiKappa a =
        OmegaPhiKappaFromWorldFromCamPhoto(q.toRotationMatrix() * CamPhotoFromCam().transpose());
    return Eigen::Vector3d(a.omega_rad, a.phi_rad, a.kappa_rad);
  };
  const Eigen::Vector3d centre = opk(world_from_cam);
  Eigen::Vector3d sum_squares = Eigen::Vector3d::Zero();
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d e = lower * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    Eigen::Vector3d d = opk(QuaternionFromRotationVector(e) * world_from_cam) - centre;
    for (int k = 0; k < 3; ++k) d[k] = WrapToPiRad(d[k]);
    sum_squares += d.cwiseAbs2();
  }
  const Eigen::Vector3d sigma_mc = (sum_squares / n).cwiseSqrt();
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(sigma[k], sigma_mc[k], 0.03 * sigma_mc[k]) << k;
}

TEST(PoseCovarianceTest, YawPitchRollSigmaMatchesMonteCarlo) {
  const Eigen::Quaterniond ned_from_imu(
      NedFromBody({RadFromDeg(300.0), RadFromDeg(20.0), RadFromDeg(-35.0)}));
  Eigen::Matrix3d covariance;
  covariance << 3e-6, -1e-6, 0, -1e-6, 2e-6, 5e-7, 0, 5e-7, 8e-6;
  const Eigen::Vector3d sigma = YawPitchRollSigmaRad(ned_from_imu, covariance);
  const Eigen::Matrix3d lower = covariance.llt().matrixL();
  std::mt19937 rng(78);
  std::normal_distribution<double> normal;
  const YawPitchRoll centre = YawPitchRollFromNedFromBody(ned_from_imu.toRotationMatrix());
  Eigen::Vector3d sum_squares = Eigen::Vector3d::Zero();
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d e = lower * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    const YawPitchRoll a = YawPitchRollFromNedFromBody(
        (QuaternionFromRotationVector(e) * ned_from_imu).toRotationMatrix());
    sum_squares += Eigen::Vector3d(WrapToPiRad(a.yaw_rad - centre.yaw_rad),
                                   WrapToPiRad(a.pitch_rad - centre.pitch_rad),
                                   WrapToPiRad(a.roll_rad - centre.roll_rad))
                       .cwiseAbs2();
  }
  const Eigen::Vector3d sigma_mc = (sum_squares / n).cwiseSqrt();
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(sigma[k], sigma_mc[k], 0.03 * sigma_mc[k]) << k;
  // A level box: a pure NED-down rotation error is all yaw.
  const Eigen::Vector3d yaw_only = YawPitchRollSigmaRad(
      Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.0, 0.0, 1e-4).asDiagonal());
  EXPECT_NEAR(yaw_only[0], 1e-2, 1e-9);
  EXPECT_NEAR(yaw_only[1], 0.0, 1e-9);
  EXPECT_NEAR(yaw_only[2], 0.0, 1e-9);
}

TEST(PoseCovarianceTest, MahalanobisOfAnAxisErrorIsItsSquaredSigmaRatio) {
  Matrix6d covariance = Matrix6d::Identity() * 0.01;
  Vector6d error = Vector6d::Zero();
  error[4] = 0.3;  // 3 sigma along y
  EXPECT_NEAR(MahalanobisSquared(error, covariance), 9.0, 1e-12);
  EXPECT_TRUE(std::isnan(MahalanobisSquared(error, -covariance)));
}

}  // namespace
}  // namespace boresight
