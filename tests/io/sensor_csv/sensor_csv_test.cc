#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../expect_input_error.h"
#include "io/sensor_csv/gnss_csv.h"
#include "io/sensor_csv/imu_csv.h"
#include "io/sensor_csv/sensor_csv_folder.h"
#include "io/sensor_csv/triggers_csv.h"

namespace boresight {
namespace {

const std::string kDataDir = std::string(BORESIGHT_TEST_DATA_DIR) + "/sensor_csv/";

SensorLog Imu(const std::string& text, const SensorCsvOptions& options = {}) {
  std::istringstream in(text);
  return ReadImuCsv(in, "imu.csv", options);
}

SensorLog Gnss(const std::string& text) {
  std::istringstream in(text);
  return ReadGnssCsv(in, "gnss.csv");
}

SensorLog Triggers(const std::string& text) {
  std::istringstream in(text);
  return ReadTriggersCsv(in, "triggers.csv");
}

const char kImuHeader[] =
    "t_log_s,gyro_x_rad_s,gyro_y_rad_s,gyro_z_rad_s,accel_x_m_s2,accel_y_m_s2,accel_z_m_s2\n";

TEST(ImuCsv, ReadsSamplesInTheImuFrame) {
  const SensorLog log = Imu(std::string("# comment\n") + kImuHeader +
                            "1.5,0.1,-0.2,0.3,1,2,-9.81\n"
                            "1.51, 0.11 ,-0.21,0.31,1.1,2.1,-9.8\n");
  ASSERT_EQ(log.imu.size(), 2u);
  EXPECT_EQ(log.imu[0].t_log_s, 1.5);
  EXPECT_EQ(log.imu[0].gyro_in_imu_rad_s, Eigen::Vector3d(0.1, -0.2, 0.3));
  EXPECT_EQ(log.imu[0].accel_in_imu_m_s2, Eigen::Vector3d(1.0, 2.0, -9.81));
  EXPECT_EQ(log.imu[1].gyro_in_imu_rad_s, Eigen::Vector3d(0.11, -0.21, 0.31));
  EXPECT_EQ(log.imu[1].instance, 0);
  EXPECT_EQ(log.report.source, "imu.csv");
  EXPECT_EQ(log.report.records_read, 2);
  EXPECT_EQ(log.report.messages_by_name.at("imu"), 2);
  EXPECT_EQ(log.report.bytes_read,
            static_cast<std::int64_t>(std::string("# comment\n").size() +
                                      std::string(kImuHeader).size() + 27 + 36));
  EXPECT_TRUE(log.report.warnings.empty());
  EXPECT_TRUE(log.mag.empty() && log.gnss.empty() && log.triggers.empty());
}

TEST(ImuCsv, ColumnsByNameAndUnknownColumnsWarned) {
  const SensorLog log =
      Imu("accel_z_m_s2,temperature_c,gyro_z_rad_s,gyro_y_rad_s,gyro_x_rad_s,t_log_s,accel_y_m_s2,"
          "accel_x_m_s2\n"
          "-9.81,25,3,2,1,7,5,4\n");
  ASSERT_EQ(log.imu.size(), 1u);
  EXPECT_EQ(log.imu[0].t_log_s, 7.0);
  EXPECT_EQ(log.imu[0].gyro_in_imu_rad_s, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(log.imu[0].accel_in_imu_m_s2, Eigen::Vector3d(4, 5, -9.81));
  ASSERT_EQ(log.report.warnings.size(), 1u);
  EXPECT_EQ(log.report.warnings[0], "imu.csv:1: column temperature_c: unknown column, ignored");
}

TEST(ImuCsv, OutOfOrderRowsAreSortedAndReportedByLine) {
  const SensorLog log = Imu(std::string(kImuHeader) +
                            "1.0,0,0,0,0,0,1\n"
                            "3.0,0,0,0,0,0,3\n"
                            "2.0,0,0,0,0,0,2\n"
                            "2.5,0,0,0,0,0,2.5\n"
                            "4.0,0,0,0,0,0,4\n");
  ASSERT_EQ(log.imu.size(), 5u);
  for (const ImuSample& sample : log.imu) EXPECT_EQ(sample.t_log_s, sample.accel_in_imu_m_s2.z());
  EXPECT_EQ(log.imu[1].t_log_s, 2.0);
  EXPECT_EQ(log.imu[2].t_log_s, 2.5);
  EXPECT_EQ(log.imu[3].t_log_s, 3.0);
  ASSERT_EQ(log.report.warnings.size(), 2u);
  EXPECT_EQ(log.report.warnings[0],
            "imu.csv:4: column t_log_s: 2 s is earlier than 3 s on line 3; rows sorted into time "
            "order");
  EXPECT_EQ(log.report.warnings[1],
            "imu.csv:5: column t_log_s: 2.5 s is earlier than 3 s on line 3; rows sorted into time "
            "order");
}

TEST(ImuCsv, OutOfOrderRowsCanBeRejected) {
  SensorCsvOptions options;
  options.sort_out_of_order_rows = false;
  EXPECT_TRUE(ThrowsInputError(
      [&] { Imu(std::string(kImuHeader) + "1,0,0,0,0,0,0\n0.5,0,0,0,0,0,0\n", options); },
      "imu.csv", 3, "column t_log_s", "0.5 s is earlier than 1 s on line 2 (times must not"));
}

TEST(ImuCsv, RepeatedTimesAreKeptAndReportedAndLongListsSummarised) {
  SensorCsvOptions options;
  options.max_listed_rows = 2;
  std::string text = kImuHeader;
  for (int i = 0; i < 5; ++i) text += "1,0,0,0,0,0,0\n";
  const SensorLog log = Imu(text, options);
  EXPECT_EQ(log.imu.size(), 5u);
  ASSERT_EQ(log.report.warnings.size(), 3u);
  EXPECT_EQ(log.report.warnings[0],
            "imu.csv:3: column t_log_s: the same time as line 2; both rows kept");
  EXPECT_EQ(log.report.warnings[1],
            "imu.csv:4: column t_log_s: the same time as line 3; both rows kept");
  EXPECT_EQ(log.report.warnings[2],
            "imu.csv: column t_log_s: 4 rows repeat the time of the row above, kept (the first 2 "
            "are listed)");
}

TEST(ImuCsv, BadInputThrowsWithFileLineAndColumn) {
  EXPECT_TRUE(ThrowsInputError([] { Imu(std::string(kImuHeader) + "1,0,abc,0,0,0,0\n"); },
                               "imu.csv", 2, "column gyro_y_rad_s", "'abc' is not a number"));
  EXPECT_TRUE(ThrowsInputError([] { Imu(std::string(kImuHeader) + "1,0,0,0,0,nan,0\n"); },
                               "imu.csv", 2, "column accel_y_m_s2", "not a finite number"));
  EXPECT_TRUE(ThrowsInputError([] { Imu(std::string(kImuHeader) + "1,0,0,0,0,0\n"); }, "imu.csv", 2,
                               "column accel_z_m_s2", "missing: the row has 6 fields"));
  EXPECT_TRUE(ThrowsInputError([] { Imu("t_log_s,gyro_x_rad_s\n1,2\n"); }, "imu.csv", 1,
                               "column gyro_y_rad_s", "missing required column"));
  EXPECT_TRUE(ThrowsInputError([] { Imu("# nothing\n"); }, "imu.csv", 0, "",
                               "file is empty: expected the header t_log_s,gyro_x_rad_s"));
  EXPECT_TRUE(ThrowsInputError([] { ReadImuCsv(kDataDir + "missing/imu.csv"); },
                               kDataDir + "missing/imu.csv", 0, "", "no such file"));
}

TEST(ImuCsv, HeaderOnlyGivesNoSamplesAndAWarning) {
  const SensorLog log = Imu(kImuHeader);
  EXPECT_TRUE(log.imu.empty());
  ASSERT_EQ(log.report.warnings.size(), 1u);
  EXPECT_EQ(log.report.warnings[0], "imu.csv:1: no data rows (the file has a header only)");
}

TEST(ImuCsv, WriteThenReadGivesTheSameSamples) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> value(-50.0, 50.0);
  std::vector<ImuSample> samples(200);
  for (size_t i = 0; i < samples.size(); ++i) {
    samples[i].t_log_s = 1234.5 + 0.005 * static_cast<double>(i) + 1e-9 * value(random);
    samples[i].gyro_in_imu_rad_s = Eigen::Vector3d(value(random), value(random), value(random));
    samples[i].accel_in_imu_m_s2 = Eigen::Vector3d(value(random), value(random), value(random));
  }
  std::stringstream text;
  WriteImuCsv(text, samples);
  const SensorLog log = ReadImuCsv(text, "imu.csv");
  ASSERT_EQ(log.imu.size(), samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    EXPECT_EQ(log.imu[i].t_log_s, samples[i].t_log_s);
    EXPECT_EQ(log.imu[i].gyro_in_imu_rad_s, samples[i].gyro_in_imu_rad_s);
    EXPECT_EQ(log.imu[i].accel_in_imu_m_s2, samples[i].accel_in_imu_m_s2);
  }
  EXPECT_TRUE(log.report.warnings.empty());
  samples[3].gyro_in_imu_rad_s.x() = std::numeric_limits<double>::infinity();
  std::ostringstream bad;
  EXPECT_THROW(WriteImuCsv(bad, samples), std::invalid_argument);
}

TEST(MagCsv, ReadsAndRoundTrips) {
  std::istringstream in("t_log_s,mag_x_gauss,mag_y_gauss,mag_z_gauss\n2,0.21,-0.01,0.43\n");
  const SensorLog log = ReadMagCsv(in, "mag.csv");
  ASSERT_EQ(log.mag.size(), 1u);
  EXPECT_EQ(log.mag[0].t_log_s, 2.0);
  EXPECT_EQ(log.mag[0].mag_in_imu_gauss, Eigen::Vector3d(0.21, -0.01, 0.43));
  EXPECT_EQ(log.report.messages_by_name.at("mag"), 1);
  std::vector<MagSample> samples(3);
  for (int i = 0; i < 3; ++i) {
    samples[i].t_log_s = 0.1 * i;
    samples[i].mag_in_imu_gauss = Eigen::Vector3d(0.1 / 3.0, -i / 7.0, 1e-5 * i);
  }
  std::stringstream text;
  WriteMagCsv(text, samples);
  const SensorLog back = ReadMagCsv(text, "mag.csv");
  ASSERT_EQ(back.mag.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(back.mag[i].t_log_s, samples[i].t_log_s);
    EXPECT_EQ(back.mag[i].mag_in_imu_gauss, samples[i].mag_in_imu_gauss);
  }
}

const char kGnssHeader[] =
    "t_log_s,gps_week,gps_tow_s,lat_deg,lon_deg,h_ellipsoid_m,h_sigma_m,v_sigma_m\n";

TEST(GnssCsv, ReadsFixesWithOptionalFields) {
  const SensorLog log = Gnss(std::string(kGnssHeader) +
                             "10,2312,389718.2,47.3769,8.5417,455.12,0.8,1.5\n"
                             "10.2,,,-33.5,-70.25,,,\n");
  ASSERT_EQ(log.gnss.size(), 2u);
  const GnssSample& a = log.gnss[0];
  EXPECT_EQ(a.t_log_s, 10.0);
  EXPECT_EQ(a.gps_week, 2312);
  EXPECT_EQ(a.gps_tow_s, 389718.2);
  EXPECT_EQ(a.lat_deg, 47.3769);
  EXPECT_EQ(a.lon_deg, 8.5417);
  EXPECT_EQ(a.h_ellipsoid_m, 455.12);
  EXPECT_EQ(a.h_sigma_m, 0.8);
  EXPECT_EQ(a.v_sigma_m, 1.5);
  EXPECT_EQ(a.fix_type, 3);
  EXPECT_TRUE(std::isnan(a.h_msl_m));
  EXPECT_TRUE(std::isnan(a.hdop));
  EXPECT_TRUE(a.velocity_in_ned_m_s.array().isNaN().all());
  const GnssSample& b = log.gnss[1];
  EXPECT_EQ(b.gps_week, -1);
  EXPECT_EQ(b.lat_deg, -33.5);
  EXPECT_EQ(b.lon_deg, -70.25);
  EXPECT_TRUE(std::isnan(b.h_ellipsoid_m));
  EXPECT_TRUE(std::isnan(b.h_sigma_m));
  EXPECT_TRUE(std::isnan(b.v_sigma_m));
  EXPECT_EQ(b.fix_type, 2);
  EXPECT_EQ(log.report.messages_by_name.at("gnss"), 2);
}

TEST(GnssCsv, OptionalColumnsMayBeLeftOut) {
  const SensorLog log = Gnss("t_log_s,lat_deg,lon_deg,h_ellipsoid_m\n1,10,20,30\n");
  ASSERT_EQ(log.gnss.size(), 1u);
  EXPECT_EQ(log.gnss[0].gps_week, -1);
  EXPECT_EQ(log.gnss[0].h_ellipsoid_m, 30.0);
  EXPECT_TRUE(std::isnan(log.gnss[0].h_sigma_m));
  EXPECT_TRUE(log.report.warnings.empty());
}

TEST(GnssCsv, BadRowsThrow) {
  const std::string h = kGnssHeader;
  EXPECT_TRUE(ThrowsInputError([&] { Gnss(h + "1,2312,,10,20,30,1,1\n"); }, "gnss.csv", 2,
                               "column gps_tow_s", "give gps_week and gps_tow_s together"));
  EXPECT_TRUE(ThrowsInputError([&] { Gnss(h + "1,2312.5,5,10,20,30,1,1\n"); }, "gnss.csv", 2,
                               "column gps_week", "'2312.5' is not an integer"));
  EXPECT_TRUE(ThrowsInputError([&] { Gnss(h + "1,-1,5,10,20,30,1,1\n"); }, "gnss.csv", 2,
                               "column gps_week", "-1 is negative"));
  EXPECT_TRUE(ThrowsInputError([&] { Gnss(h + "1,2312,604800,10,20,30,1,1\n"); }, "gnss.csv", 2,
                               "column gps_tow_s", "outside 0..<604800"));
  EXPECT_TRUE(ThrowsInputError([&] { Gnss(h + "1,2312,5,90.5,20,30,1,1\n"); }, "gnss.csv", 2,
                               "column lat_deg", "90.5 is outside -90..90"));
  EXPECT_TRUE(ThrowsInputError([&] { Gnss(h + "1,2312,5,10,-181,30,1,1\n"); }, "gnss.csv", 2,
                               "column lon_deg", "-181 is outside -180..180"));
  EXPECT_TRUE(ThrowsInputError([&] { Gnss(h + "1,2312,5,10,20,30,0,1\n"); }, "gnss.csv", 2,
                               "column h_sigma_m", "must be positive, got 0"));
  EXPECT_TRUE(ThrowsInputError([&] { Gnss(h + "1,2312,5,,20,30,1,1\n"); }, "gnss.csv", 2,
                               "column lat_deg", "empty, a number is required"));
  EXPECT_TRUE(ThrowsInputError([] { Gnss("t_log_s,gps_week,lat_deg,lon_deg,h_ellipsoid_m\n"); },
                               "gnss.csv", 1, "column gps_tow_s", "come together"));
}

TEST(GnssCsv, WriteThenReadGivesTheSameFixes) {
  std::vector<GnssSample> samples(3);
  samples[0].t_log_s = 100.125;
  samples[0].gps_week = 2312;
  samples[0].gps_tow_s = 389718.2;
  samples[0].lat_deg = 47.376912345678;
  samples[0].lon_deg = -8.541712345678;
  samples[0].h_ellipsoid_m = 455.123;
  samples[0].h_sigma_m = 0.8;
  samples[0].v_sigma_m = 1.5;
  samples[1] = samples[0];
  samples[1].t_log_s = 100.325;
  samples[1].gps_week = -1;
  samples[1].h_ellipsoid_m = std::numeric_limits<double>::quiet_NaN();
  samples[1].h_sigma_m = std::numeric_limits<double>::quiet_NaN();
  samples[1].v_sigma_m = std::numeric_limits<double>::quiet_NaN();
  samples[2] = samples[0];
  samples[2].t_log_s = 100.525;
  samples[2].lat_deg = -1.0 / 3.0;
  std::stringstream text;
  WriteGnssCsv(text, samples);
  const SensorLog log = ReadGnssCsv(text, "gnss.csv");
  ASSERT_EQ(log.gnss.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    const GnssSample& got = log.gnss[i];
    const GnssSample& want = samples[i];
    EXPECT_EQ(got.t_log_s, want.t_log_s);
    EXPECT_EQ(got.gps_week, want.gps_week);
    if (want.gps_week >= 0) {
      EXPECT_EQ(got.gps_tow_s, want.gps_tow_s);
    }
    EXPECT_EQ(got.lat_deg, want.lat_deg);
    EXPECT_EQ(got.lon_deg, want.lon_deg);
    EXPECT_EQ(std::isnan(got.h_ellipsoid_m), std::isnan(want.h_ellipsoid_m));
    if (!std::isnan(want.h_ellipsoid_m)) {
      EXPECT_EQ(got.h_ellipsoid_m, want.h_ellipsoid_m);
    }
    EXPECT_EQ(std::isnan(got.h_sigma_m), std::isnan(want.h_sigma_m));
    if (!std::isnan(want.h_sigma_m)) {
      EXPECT_EQ(got.h_sigma_m, want.h_sigma_m);
    }
  }
  samples[0].v_sigma_m = -1.0;
  std::ostringstream bad;
  EXPECT_THROW(WriteGnssCsv(bad, samples), std::invalid_argument);
}

TEST(TriggersCsv, ReadsEventsWithAndWithoutImageNames) {
  SensorLog log = Triggers("t_log_s,image\n5.5,IMG_1.JPG\n6.5,\n");
  ASSERT_EQ(log.triggers.size(), 2u);
  EXPECT_EQ(log.triggers[0].t_log_s, 5.5);
  EXPECT_EQ(log.triggers[0].image, "IMG_1.JPG");
  EXPECT_EQ(log.triggers[0].source, "csv");
  EXPECT_EQ(log.triggers[0].sequence, -1);
  EXPECT_EQ(log.triggers[1].image, "");
  EXPECT_EQ(log.report.messages_by_name.at("trigger"), 2);
  log = Triggers("t_log_s\n7\n8\n");
  ASSERT_EQ(log.triggers.size(), 2u);
  EXPECT_EQ(log.triggers[1].t_log_s, 8.0);
}

TEST(TriggersCsv, BadImageNamesThrow) {
  EXPECT_TRUE(ThrowsInputError([] { Triggers("t_log_s,image\n1,photos/IMG_1.JPG\n"); },
                               "triggers.csv", 2, "column image", "has a folder"));
  EXPECT_TRUE(ThrowsInputError([] { Triggers("t_log_s,image\n1,A.JPG\n2,A.JPG\n"); },
                               "triggers.csv", 3, "column image",
                               "image 'A.JPG' already has an event (line 2)"));
}

TEST(TriggersCsv, WriteThenReadGivesTheSameEvents) {
  std::vector<TriggerEvent> events(3);
  events[0].t_log_s = 1.0 / 3.0;
  events[0].image = "IMG, 1.JPG";  // a comma: written in quotes
  events[1].t_log_s = 2.5;
  events[2].t_log_s = 3.75;
  events[2].image = "IMG_3.JPG";
  std::stringstream text;
  WriteTriggersCsv(text, events);
  const SensorLog log = ReadTriggersCsv(text, "triggers.csv");
  ASSERT_EQ(log.triggers.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(log.triggers[i].t_log_s, events[i].t_log_s);
    EXPECT_EQ(log.triggers[i].image, events[i].image);
  }
  events[1].image = "a/b.JPG";
  std::ostringstream bad;
  EXPECT_THROW(WriteTriggersCsv(bad, events), std::invalid_argument);
}

TEST(SensorCsvFolder, ReadsEveryFileAndMergesTheReports) {
  const SensorLog log = ReadSensorCsvFolder(kDataDir + "example");
  ASSERT_EQ(log.imu.size(), 4u);
  EXPECT_EQ(log.imu[2].t_log_s, 100.02);  // sorted: line 6 held 100.020 after 100.030
  EXPECT_EQ(log.imu[3].t_log_s, 100.03);
  EXPECT_EQ(log.imu[2].accel_in_imu_m_s2.z(), -9.81);
  EXPECT_EQ(log.mag.size(), 2u);
  ASSERT_EQ(log.gnss.size(), 2u);
  EXPECT_EQ(log.gnss[1].gps_tow_s, 389718.4);
  ASSERT_EQ(log.triggers.size(), 2u);
  EXPECT_EQ(log.triggers[1].image, "IMG_0002.JPG");
  EXPECT_EQ(log.report.source, kDataDir + "example");
  EXPECT_EQ(log.report.records_read, 10);
  EXPECT_EQ(log.report.messages_by_name.at("imu"), 4);
  EXPECT_EQ(log.report.messages_by_name.at("trigger"), 2);
  ASSERT_EQ(log.report.warnings.size(), 1u);
  EXPECT_EQ(log.report.warnings[0],
            kDataDir +
                "example/imu.csv:6: column t_log_s: 100.02 s is earlier than 100.03 s on line 5; "
                "rows sorted into time order");
}

TEST(SensorCsvFolder, FolderWithoutSensorFilesThrows) {
  EXPECT_TRUE(ThrowsInputError([] { ReadSensorCsvFolder(kDataDir); }, kDataDir, 0, "",
                               "none of imu.csv, mag.csv, gnss.csv, triggers.csv"));
  EXPECT_TRUE(ThrowsInputError([] { ReadSensorCsvFolder(kDataDir + "README.md"); },
                               kDataDir + "README.md", 0, "", "not a folder"));
}

}  // namespace
}  // namespace boresight
