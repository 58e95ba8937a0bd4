// Static-period detection and gyro bias on synthetic streams with known rest periods.
#include "calib/imu/static_detection.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "calib/geometry/angles.h"
#include "calib/imu/imu_calibration.h"
#include "synthetic_imu.h"

namespace boresight {
namespace {

using testing::ImuErrors;
using testing::Motion;
using testing::SimulateImu;

// At rest on [0, 10) and [20, 30], turning about z at 1 rad/s peak between.
Motion RestTurnRest() {
  auto rate = [](double t) {
    return (t > 10.0 && t < 20.0) ? std::sin(kPi * (t - 10.0) / 10.0) : 0.0;
  };
  auto yaw = [](double t) {
    if (t <= 10.0) return 0.0;
    const double end = 20.0 / kPi;  // integral of the rate over the turn
    if (t >= 20.0) return end;
    return (10.0 / kPi) * (1.0 - std::cos(kPi * (t - 10.0) / 10.0));
  };
  return {[=](double t) { return Eigen::Quaterniond(RotZ(yaw(t))); },
          [=](double t) { return Eigen::Vector3d(0.0, 0.0, rate(t)); },
          [](double) -> Eigen::Vector3d { return Eigen::Vector3d::Zero(); }};
}

TEST(StaticDetectionTest, FindsBothRestPeriodsAndTheGyroBias) {
  ImuErrors errors;
  errors.gyro_bias_in_imu_rad_s = Eigen::Vector3d(RadFromDeg(0.5), RadFromDeg(-0.3), 0.002);
  errors.gyro_noise_rad_s = RadFromDeg(0.05);
  errors.accel_noise_m_s2 = 0.02;
  const auto imu = SimulateImu(RestTurnRest(), 0.0, 30.0, 200.0, errors);
  const StaticDetectionResult found = DetectStaticIntervals(imu);
  ASSERT_EQ(found.intervals.size(), 2u);
  // Each interval is inside its rest period and loses at most half a window plus the slow start.
  EXPECT_GE(found.intervals[0].start_t_log_s, 0.0);
  EXPECT_LE(found.intervals[0].end_t_log_s, 10.5);
  EXPECT_GT(found.intervals[0].end_t_log_s - found.intervals[0].start_t_log_s, 9.0);
  EXPECT_GE(found.intervals[1].start_t_log_s, 19.5);
  EXPECT_GT(found.intervals[1].end_t_log_s - found.intervals[1].start_t_log_s, 9.0);
  EXPECT_EQ(found.gaps, 0);

  const GyroBiasEstimate bias = EstimateGyroBias(found.intervals);
  EXPECT_EQ(bias.interval_count, 2);
  for (int axis = 0; axis < 3; ++axis) {
    // The white-noise sigma of the mean is 0.05 deg/s / sqrt(~3800) = 0.0008 deg/s.
    EXPECT_NEAR(bias.sigma_rad_s(axis), RadFromDeg(0.05) / std::sqrt(bias.sample_count),
                0.1 * RadFromDeg(0.05) / std::sqrt(bias.sample_count));
    EXPECT_NEAR(bias.bias_in_imu_rad_s(axis), errors.gyro_bias_in_imu_rad_s(axis),
                4.0 * bias.sigma_rad_s(axis));
  }
}

TEST(StaticDetectionTest, ConstantTurnIsNotRest) {
  // A turntable at a constant 30 deg/s: zero gyro variance, but not at rest.
  const Motion spin{[](double t) { return Eigen::Quaterniond(RotZ(RadFromDeg(30.0) * t)); },
                    [](double) { return Eigen::Vector3d(0.0, 0.0, RadFromDeg(30.0)); },
                    [](double) -> Eigen::Vector3d { return Eigen::Vector3d::Zero(); }};
  const auto imu = SimulateImu(spin, 0.0, 10.0, 100.0);
  EXPECT_TRUE(DetectStaticIntervals(imu).intervals.empty());
}

TEST(StaticDetectionTest, ShortRestIsCountedNotReturned) {
  auto rate = [](double t) { return (t > 1.0 && t < 3.0) ? 0.0 : 0.5 * std::sin(5.0 * t); };
  const Motion motion{[](double) { return Eigen::Quaterniond::Identity(); },
                      [=](double t) { return Eigen::Vector3d(rate(t), 0.0, 0.0); },
                      [](double) -> Eigen::Vector3d { return Eigen::Vector3d::Zero(); }};
  const auto imu = SimulateImu(motion, 0.0, 6.0, 100.0);
  const StaticDetectionResult found = DetectStaticIntervals(imu);
  EXPECT_TRUE(found.intervals.empty());
  EXPECT_EQ(found.short_intervals_dropped, 1);
}

TEST(StaticDetectionTest, GapSplitsAnIntervalAndIsCounted) {
  auto imu = SimulateImu(testing::StillMotion(Eigen::Quaterniond::Identity()), 0.0, 10.0, 100.0);
  for (std::size_t i = 500; i < imu.size(); ++i) imu[i].t_log_s += 5.0;  // 5 s hole at t = 5
  const StaticDetectionResult found = DetectStaticIntervals(imu);
  EXPECT_EQ(found.gaps, 1);
  ASSERT_EQ(found.intervals.size(), 2u);
  EXPECT_LT(found.intervals[0].end_t_log_s, 5.0);
  EXPECT_GE(found.intervals[1].start_t_log_s, 10.0);
}

TEST(StaticDetectionTest, OtherInstancesAreSkippedAndTimeMustAdvance) {
  auto imu = SimulateImu(testing::StillMotion(Eigen::Quaterniond::Identity()), 0.0, 5.0, 100.0);
  ImuSample other = imu[3];
  other.instance = 1;
  other.t_log_s = -100.0;
  imu.insert(imu.begin() + 4, other);
  const StaticDetectionResult found = DetectStaticIntervals(imu);
  EXPECT_EQ(found.samples_of_other_instances, 1);
  ASSERT_EQ(found.intervals.size(), 1u);
  EXPECT_EQ(found.intervals[0].sample_count, 501);
  imu[10].t_log_s = imu[9].t_log_s;
  EXPECT_THROW(DetectStaticIntervals(imu), std::invalid_argument);
  EXPECT_THROW(EstimateGyroBias({}), std::invalid_argument);
}

}  // namespace
}  // namespace boresight
