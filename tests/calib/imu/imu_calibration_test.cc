// Multi-position accelerometer calibration and the application of an IMU calibration.
#include "calib/imu/imu_calibration.h"

#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "calib/geometry/angles.h"
#include "calib/geometry/rotation.h"
#include "synthetic_imu.h"

namespace boresight {
namespace {

const Eigen::Vector3d kBias_m_s2(0.30, -0.20, 0.45);  // 30, 20, 46 mg
const Eigen::Vector3d kScale(1.02, 0.985, 1.01);

// Raw mean reading of a pose: raw = true / scale + bias, true = -g rotated into imu.
Eigen::Vector3d RawPose(const YawPitchRoll& pose, double noise_m_s2, std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, noise_m_s2);
  const Eigen::Vector3d true_in_imu =
      testing::SpecificForceInImu(Eigen::Quaterniond(NedFromBody(pose)), Eigen::Vector3d::Zero());
  return true_in_imu.cwiseQuotient(kScale) + kBias_m_s2 +
         Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
}

// Six faces: each axis down and up, plus tilted poses.
std::vector<YawPitchRoll> Poses(int extra) {
  std::vector<YawPitchRoll> poses = {{0.0, 0.0, 0.0},
                                     {0.0, 0.0, kPi},
                                     {0.0, kPi / 2 - 1e-3, 0.0},
                                     {0.0, -kPi / 2 + 1e-3, 0.0},
                                     {0.0, 0.0, kPi / 2},
                                     {0.0, 0.0, -kPi / 2}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int i = 0; i < extra; ++i) poses.push_back({angle(rng), 0.5 * angle(rng), angle(rng)});
  return poses;
}

TEST(AccelCalibrationTest, RecoversBiasAndScaleFromSixFacesExactly) {
  std::mt19937 rng(1);
  std::vector<Eigen::Vector3d> means;
  for (const YawPitchRoll& pose : Poses(0)) means.push_back(RawPose(pose, 0.0, rng));
  const AccelCalibration fit = CalibrateAccelerometer(means);
  EXPECT_TRUE(fit.bias_in_imu_m_s2.isApprox(kBias_m_s2, 1e-9));
  EXPECT_TRUE(fit.scale.isApprox(kScale, 1e-9));
  EXPECT_LT(fit.rms_residual_m_s2, 1e-9);
}

TEST(AccelCalibrationTest, RecoversBiasAndScaleFromNoisyPoses) {
  // Pose means of ~1000 samples at 0.04 m/s^2 noise: 1.3 mm/s^2 per axis.
  std::mt19937 rng(2);
  std::vector<Eigen::Vector3d> means;
  for (const YawPitchRoll& pose : Poses(12)) means.push_back(RawPose(pose, 1.3e-3, rng));
  const AccelCalibration fit = CalibrateAccelerometer(means);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(fit.bias_in_imu_m_s2(axis), kBias_m_s2(axis), 3e-3);  // 0.3 mg
    EXPECT_NEAR(fit.scale(axis), kScale(axis), 5e-4);
    EXPECT_GT(fit.bias_sigma_m_s2(axis), 0.0);
    EXPECT_NEAR(fit.bias_in_imu_m_s2(axis), kBias_m_s2(axis), 4.0 * fit.bias_sigma_m_s2(axis));
  }
  EXPECT_LT(fit.rms_residual_m_s2, 4e-3);
  EXPECT_EQ(fit.residual_per_pose_m_s2.size(), means.size());
}

TEST(AccelCalibrationTest, CalibratedRestReadsGravityAndLevels) {
  std::mt19937 rng(3);
  std::vector<Eigen::Vector3d> means;
  for (const YawPitchRoll& pose : Poses(0)) means.push_back(RawPose(pose, 0.0, rng));
  const AccelCalibration fit = CalibrateAccelerometer(means);
  ImuCalibration calibration;
  calibration.accel_bias_in_imu_m_s2 = fit.bias_in_imu_m_s2;
  calibration.accel_scale = fit.scale;
  calibration.gyro_bias_in_imu_rad_s = Eigen::Vector3d(0.01, 0.02, 0.03);
  ImuSample raw;
  raw.accel_in_imu_m_s2 = means[0];  // level pose
  raw.gyro_in_imu_rad_s = Eigen::Vector3d(0.01, 0.02, 0.03);
  raw.instance = 2;
  const ImuSample calibrated = ApplyImuCalibration(calibration, raw);
  EXPECT_TRUE(
      calibrated.accel_in_imu_m_s2.isApprox(Eigen::Vector3d(0, 0, -testing::kGravity_m_s2), 1e-9));
  EXPECT_LT(calibrated.gyro_in_imu_rad_s.norm(), 1e-15);
  EXPECT_EQ(calibrated.instance, 2);
  // Uncalibrated, the 30 mg x bias tilts the level box by about 1.75 deg.
  EXPECT_GT(std::abs(raw.accel_in_imu_m_s2.x() / raw.accel_in_imu_m_s2.z()), RadFromDeg(1.5));
}

TEST(AccelCalibrationTest, RejectsTooFewOrDegeneratePoses) {
  std::mt19937 rng(4);
  std::vector<Eigen::Vector3d> five;
  for (const YawPitchRoll& pose : Poses(0)) five.push_back(RawPose(pose, 0.0, rng));
  five.pop_back();
  EXPECT_THROW(CalibrateAccelerometer(five), std::invalid_argument);
  // Eight poses that are all nearly level: the z scale and bias cannot be separated.
  std::vector<Eigen::Vector3d> level;
  for (int i = 0; i < 8; ++i) {
    level.push_back(RawPose({0.3 * i, 1e-4 * i, -1e-4 * i}, 0.0, rng));
  }
  EXPECT_THROW(CalibrateAccelerometer(level), std::runtime_error);
}

}  // namespace
}  // namespace boresight
