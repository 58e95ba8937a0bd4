// End-to-end: `boresight attitude` on a DataFlash log written by the project's writer from a
// known motion (level box at rest, a 90 deg turn about the vertical, rest again), by both methods.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "calib/geometry/angles.h"
#include "calib/geometry/rotation.h"
#include "calib/time/gps_time.h"
#include "io/csv_table.h"
#include "io/dataflash/dataflash_writer.h"
#include "io/exif/camera_time.h"
#include "run_boresight.h"

namespace boresight {
namespace {

namespace fs = std::filesystem;
using testing::RunBoresight;

constexpr double kGravity_m_s2 = 9.80665;
constexpr double kStartYawDeg = 40.0;
constexpr double kTurnRateDegS = 10.0;
constexpr double kTurnStartS = 30.0;
constexpr double kTurnEndS = 39.0;  // 90 deg of turn
constexpr double kEndS = 70.0;

double TrueYawDeg(double t_s) {
  const double turned = std::clamp(t_s - kTurnStartS, 0.0, kTurnEndS - kTurnStartS);
  return kStartYawDeg + kTurnRateDegS * turned;
}

// A level box: specific force -g along z, gyro about z during the turn, the Earth's field
// (0.2 gauss north, 0.43 gauss down) seen in the turning box.
SensorLog SimulatedLog() {
  SensorLog log;
  const Eigen::Vector3d field_in_ned_gauss(0.2, 0.0, 0.43);
  for (int i = 0; i <= static_cast<int>(kEndS * 200); ++i) {
    const double t = 1.0 + i / 200.0;
    const Eigen::Matrix3d ned_from_imu = NedFromBody({RadFromDeg(TrueYawDeg(t - 1.0)), 0, 0});
    ImuSample imu;
    imu.t_log_s = t;
    const double rate = (t - 1.0 > kTurnStartS && t - 1.0 < kTurnEndS) ? kTurnRateDegS : 0.0;
    imu.gyro_in_imu_rad_s = Eigen::Vector3d(0, 0, RadFromDeg(rate));
    imu.accel_in_imu_m_s2 = Eigen::Vector3d(0, 0, -kGravity_m_s2);
    log.imu.push_back(imu);
    if (i % 4 == 0) {
      MagSample mag;
      mag.t_log_s = t;
      mag.mag_in_imu_gauss = ned_from_imu.transpose() * field_in_ned_gauss;
      log.mag.push_back(mag);
    }
    if (i % 40 == 0) {
      GnssSample fix;
      fix.t_log_s = t + 0.08;  // arrives a little after the fix
      fix.gps_week = 2300;
      fix.gps_tow_s = 300000.0 + (t - 1.0);
      fix.fix_type = 3;
      fix.num_satellites = 9;
      fix.hdop = 0.9;
      fix.lat_deg = 48.2;
      fix.lon_deg = 16.37;
      fix.h_msl_m = 180.0;
      fix.h_ellipsoid_m = 224.0;
      fix.h_sigma_m = 2.5;
      fix.v_sigma_m = 4.0;
      log.gnss.push_back(fix);
    }
  }
  // Hot-shoe pulses every 5 s from 6 s on; the pulse of the 4th photo was not logged.
  for (int k = 0; k < 12; ++k) {
    if (k == 3) continue;
    log.triggers.push_back({1.0 + 6.0 + 5.0 * k, "CAM", k + 1, "", 0});
  }
  return log;
}

// UTC of a log time (the simulated GNSS arrives 0.08 s after its fix; the fit cannot see a
// constant delay, so it maps the arrival times onto the fixes' times).
std::int64_t UtcNsOfLogTime(double t_log_s) {
  return UtcNsFromGpsWeekTow(2300, 300000.0 + (t_log_s - 1.0) - 0.08);
}

class AttitudeCliTest : public ::testing::TestWithParam<std::string> {};

TEST_P(AttitudeCliTest, RecoversTheTurnFromADataflashLog) {
  const std::string method = GetParam();
  const fs::path folder = fs::temp_directory_path() / ("boresight_attitude_" + method);
  fs::remove_all(folder);
  fs::create_directories(folder);
  {
    std::ofstream bin(folder / "box.bin", std::ios::binary);
    WriteDataflash(SimulatedLog(), bin);
  }
  const testing::CommandResult run =
      RunBoresight("attitude --log " + (folder / "box.bin").string() + " --method " + method +
                       " --every 20 --out " + (folder / "out").string(),
                   folder);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream csv(folder / "out" / "attitude.csv");
  const CsvTable table = CsvTable::Parse(csv, "attitude.csv");
  ASSERT_GT(table.num_rows(), 100);
  int checked = 0;
  for (int row = 0; row < table.num_rows(); ++row) {
    const double t_s = table.Number(row, table.RequireColumn("t_log_s")) - 1.0;
    if (t_s < 5.0) continue;  // let the heading settle
    const double yaw = table.Number(row, table.RequireColumn("yaw_deg"));
    EXPECT_NEAR(WrapTo180Deg(yaw - TrueYawDeg(t_s)), 0.0, 1.0) << method << " t " << t_s;
    EXPECT_NEAR(table.Number(row, table.RequireColumn("roll_deg")), 0.0, 0.2);
    EXPECT_NEAR(table.Number(row, table.RequireColumn("pitch_deg")), 0.0, 0.2);
    EXPECT_FALSE(table.Text(row, table.RequireColumn("t_utc")).empty());
    const std::string sigma = table.Text(row, table.RequireColumn("sigma_yaw_deg"));
    if (method == "smoother") {
      EXPECT_GT(table.Number(row, table.RequireColumn("sigma_yaw_deg")), 0.0);
    } else {
      EXPECT_TRUE(sigma.empty());  // the paper's method gives no uncertainty
    }
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(AttitudeExposuresTest, PairsPhotosWithPulsesAndGivesTheAttitudeAtEachExposure) {
  const fs::path folder = fs::temp_directory_path() / "boresight_attitude_exposures";
  fs::remove_all(folder);
  fs::create_directories(folder);
  {
    std::ofstream bin(folder / "box.bin", std::ios::binary);
    WriteDataflash(SimulatedLog(), bin);
  }
  // The camera clock runs 2 h 13.25 s behind UTC (a time zone and a badly set clock).
  const std::int64_t cam_minus_utc_ns = -7213250000000LL;
  {
    std::ofstream images(folder / "images.csv");
    images << "image,t_cam\n";
    for (int k = 0; k < 12; ++k) {
      const double t_log_s = 1.0 + 6.0 + 5.0 * k;
      images << "IMG_" << 100 + k << ".JPG,"
             << FormatIsoCameraTime(
                    CameraTime::FromTCamNs(UtcNsOfLogTime(t_log_s) + cam_minus_utc_ns))
             << "\n";
    }
  }
  const testing::CommandResult run =
      RunBoresight("attitude --log " + (folder / "box.bin").string() + " --images " +
                       (folder / "images.csv").string() + " --out " + (folder / "out").string(),
                   folder);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("12 photos, 11 events: 11 paired"), std::string::npos) << run.output;
  std::ifstream csv(folder / "out" / "exposures.csv");
  const CsvTable table = CsvTable::Parse(csv, "exposures.csv");
  ASSERT_EQ(table.num_rows(), 12);
  for (int row = 0; row < table.num_rows(); ++row) {
    const std::string image = table.Text(row, table.RequireColumn("image"));
    const int k = std::stoi(image.substr(4, 3)) - 100;
    const std::string source = table.Text(row, table.RequireColumn("time_source"));
    EXPECT_EQ(source, k == 3 ? "camera_clock" : "trigger_event") << image;
    const double t_log_s = table.Number(row, table.RequireColumn("t_log_s"));
    EXPECT_NEAR(t_log_s, 1.0 + 6.0 + 5.0 * k, k == 3 ? 0.01 : 1e-6) << image;
    const double yaw = table.Number(row, table.RequireColumn("yaw_deg"));
    EXPECT_NEAR(WrapTo180Deg(yaw - TrueYawDeg(t_log_s - 1.0)), 0.0, 1.0) << image;
    EXPECT_GT(table.Number(row, table.RequireColumn("sigma_yaw_deg")), 0.0);
  }
  std::ifstream events_csv(folder / "out" / "events.csv");
  const CsvTable events = CsvTable::Parse(events_csv, "events.csv");
  ASSERT_EQ(events.num_rows(), 11);
  for (int row = 0; row < events.num_rows(); ++row) {
    EXPECT_FALSE(events.Text(row, events.RequireColumn("paired_image")).empty());
  }
}

// Six static poses joined by 90 deg turns about the box's x and y axes (the multi-position
// routine), with an accelerometer bias: `attitude` must find and apply the calibration itself.
TEST(AttitudeCalibrationTest, FindsTheMultiPositionSegmentAndCalibratesTheAccelerometer) {
  const Eigen::Vector3d accel_bias_m_s2(0.3, -0.2, 0.25);
  SensorLog log;
  Eigen::Matrix3d ned_from_imu = Eigen::Matrix3d::Identity();
  double t = 1.0;
  const auto rest = [&](double duration_s) {
    for (int i = 0; i < static_cast<int>(duration_s * 200); ++i, t += 0.005) {
      ImuSample imu;
      imu.t_log_s = t;
      imu.accel_in_imu_m_s2 =
          ned_from_imu.transpose() * Eigen::Vector3d(0, 0, -kGravity_m_s2) + accel_bias_m_s2;
      log.imu.push_back(imu);
    }
  };
  // A quarter turn about a body axis in 1 s, integrated in the same 5 ms steps as the samples.
  const auto turn = [&](const Eigen::Vector3d& axis_in_imu) {
    const double rate_rad_s = RadFromDeg(90.0);
    for (int i = 0; i < 200; ++i, t += 0.005) {
      ImuSample imu;
      imu.t_log_s = t;
      imu.gyro_in_imu_rad_s = rate_rad_s * axis_in_imu;
      imu.accel_in_imu_m_s2 =
          ned_from_imu.transpose() * Eigen::Vector3d(0, 0, -kGravity_m_s2) + accel_bias_m_s2;
      log.imu.push_back(imu);
      ned_from_imu =
          ned_from_imu * Eigen::AngleAxisd(rate_rad_s * 0.005, axis_in_imu).toRotationMatrix();
    }
  };
  rest(10.0);
  for (int k = 0; k < 3; ++k) {
    turn(Eigen::Vector3d::UnitX());  // right side down, on its side, upside down
    rest(8.0);
  }
  turn(Eigen::Vector3d::UnitX());  // level again
  turn(Eigen::Vector3d::UnitY());  // nose up
  rest(8.0);
  turn(-Eigen::Vector3d::UnitY());
  turn(-Eigen::Vector3d::UnitY());  // nose down
  rest(8.0);
  turn(Eigen::Vector3d::UnitY());  // level
  rest(10.0);

  const fs::path folder = fs::temp_directory_path() / "boresight_attitude_calibration";
  fs::remove_all(folder);
  fs::create_directories(folder);
  {
    std::ofstream bin(folder / "box.bin", std::ios::binary);
    WriteDataflash(log, bin);
  }
  const testing::CommandResult run =
      RunBoresight("attitude --log " + (folder / "box.bin").string() +
                       " --method smoother "
                       "--out " +
                       (folder / "out").string(),
                   folder);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const size_t at = run.output.find("accelerometer calibrated from ");
  ASSERT_NE(at, std::string::npos) << run.output;
  std::istringstream line(run.output.substr(run.output.find("bias ", at) + 5));
  Eigen::Vector3d bias;
  line >> bias.x() >> bias.y() >> bias.z();
  EXPECT_LT((bias - accel_bias_m_s2).norm(), 0.02) << run.output;
  // Back at rest and level at the end: roll and pitch come out level, the bias having been removed.
  std::ifstream csv(folder / "out" / "attitude.csv");
  const CsvTable table = CsvTable::Parse(csv, "attitude.csv");
  const int last = table.num_rows() - 1;
  EXPECT_NEAR(table.Number(last, table.RequireColumn("roll_deg")), 0.0, 0.3);
  EXPECT_NEAR(table.Number(last, table.RequireColumn("pitch_deg")), 0.0, 0.3);
}

INSTANTIATE_TEST_SUITE_P(Methods, AttitudeCliTest, ::testing::Values("paper", "smoother"));

TEST(AttitudeCliErrorTest, MissingLogIsAnInputError) {
  const fs::path folder = fs::temp_directory_path() / "boresight_attitude_missing";
  fs::create_directories(folder);
  const testing::CommandResult run =
      RunBoresight("attitude --log /nonexistent/box.bin --out " + folder.string(), folder);
  EXPECT_EQ(run.exit_code, 3) << run.output;
  EXPECT_NE(run.output.find("/nonexistent/box.bin"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace boresight
