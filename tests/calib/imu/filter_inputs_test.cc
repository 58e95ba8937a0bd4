// Bad input to the attitude filter is rejected, counted and reported, never dropped silently.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "calib/imu/filter_inputs.h"
#include "calib/imu/filter_smoother.h"

namespace boresight {
namespace {

SensorLog StaticLog(int samples) {
  SensorLog log;
  for (int i = 0; i < samples; ++i) {
    ImuSample s;
    s.t_log_s = 0.005 * i;
    s.accel_in_imu_m_s2 = {0.0, 0.0, -9.80665};
    log.imu.push_back(s);
  }
  return log;
}

TEST(FilterInputsTest, RejectsAndCountsBadImuSamples) {
  SensorLog log = StaticLog(100);
  log.imu[10].gyro_in_imu_rad_s.x() = std::numeric_limits<double>::quiet_NaN();
  log.imu[20].t_log_s = log.imu[19].t_log_s;  // time does not increase
  log.imu[30].instance = 1;                   // another IMU
  log.imu[60].t_log_s += 0.0;
  for (int i = 70; i < 100; ++i) log.imu[i].t_log_s += 0.5;  // a gap of 0.5 s
  FilterReport report;
  const FilterInputs in = PrepareFilterInputs(log, AttitudeFilterOptions{}, &report);
  EXPECT_EQ(report.imu.rejected, 2);
  EXPECT_EQ(report.imu.other_instance, 1);
  EXPECT_EQ(report.imu.used, 97);
  EXPECT_EQ(report.imu_gaps, 1);
  EXPECT_EQ(in.imu.size(), 97u);
  ASSERT_EQ(report.warnings.size(), 3u);
  EXPECT_NE(report.warnings[0].find("IMU sample 10"), std::string::npos);
  EXPECT_NE(report.warnings[1].find("IMU sample 20"), std::string::npos);
  EXPECT_NE(report.warnings[2].find("gap"), std::string::npos);
}

TEST(FilterInputsTest, ThrowsWithoutUsableImuOrGnss) {
  FilterReport report;
  EXPECT_THROW(PrepareFilterInputs(StaticLog(1), AttitudeFilterOptions{}, &report),
               std::invalid_argument);
  AttitudeFilterOptions gnss;
  gnss.use_gnss = true;
  EXPECT_THROW(PrepareFilterInputs(StaticLog(50), gnss, &report), std::invalid_argument);
}

TEST(FilterInputsTest, InvalidOptionsThrowNamingTheField) {
  AttitudeFilterOptions o;
  o.epoch_interval_s = 0.0;
  try {
    SmoothAttitude(StaticLog(50), o);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("epoch_interval_s"), std::string::npos);
  }
}

TEST(FilterInputsTest, StaticLevelBoxGivesLevelAttitudeAtEverySample) {
  const AttitudeFilterResult r = SmoothAttitude(StaticLog(400), AttitudeFilterOptions{});
  ASSERT_EQ(r.smoothed.size(), 400u);
  EXPECT_TRUE(r.report.alignment_static);
  for (const AttitudeEstimate& e : r.smoothed) {
    const Eigen::Vector3d down_in_imu = e.ned_from_imu.conjugate() * Eigen::Vector3d::UnitZ();
    EXPECT_NEAR(down_in_imu.z(), 1.0, 1e-9);
  }
}

}  // namespace
}  // namespace boresight
