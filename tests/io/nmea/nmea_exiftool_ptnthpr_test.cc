// ExifTool's PTNTHPR sample (tests/data/nmea/exiftool/Geotag2_PTNTHPR.log, see PROVENANCE.txt):
// four $PTNTHPR lines with wrong checksums between three valid $GPRMC lines.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "calib/geometry/angles.h"
#include "calib/time/civil_time.h"
#include "io/nmea/nmea_fields.h"
#include "io/nmea/nmea_reader.h"

namespace boresight {
namespace {

const std::string kPath =
    std::string(BORESIGHT_TEST_DATA_DIR) + "/nmea/exiftool/Geotag2_PTNTHPR.log";

TEST(NmeaExiftoolPtnthprTest, WrongChecksumsAreReportedAndRejected) {
  const NmeaReadResult result = ReadNmeaFile(kPath);
  const NmeaReport& report = result.report;
  EXPECT_EQ(report.lines, 7);
  EXPECT_EQ(report.Lines(NmeaProblemKind::kBadChecksum), (std::vector<int>{1, 3, 5, 7}));
  ASSERT_EQ(report.problems.size(), 4u);
  const std::vector<std::string> expected = {
      "checksum 6E given, 69 computed", "checksum 6C given, 62 computed",
      "checksum 73 given, 50 computed", "checksum 7E given, 5D computed"};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NE(report.problems[i].detail.find(expected[i]), std::string::npos)
        << report.problems[i].detail;
    EXPECT_FALSE(report.problems[i].kept);
  }
  EXPECT_EQ(report.problems[1].byte_offset, 109);  // line 3 starts after 36 + 1 + 71 + 1 bytes
  EXPECT_EQ(report.read.bad_records, 4);
  EXPECT_TRUE(result.stream.attitudes.empty());
  EXPECT_EQ(result.stream.fixes.size(), 3u);
  EXPECT_EQ(report.read.messages_by_name.at("RMC"), 3);
  EXPECT_EQ(report.read.messages_by_name.count("PTNTHPR"), 0u);
}

TEST(NmeaExiftoolPtnthprTest, AcceptOptionReadsTheAttitudes) {
  NmeaReadOptions options;
  options.accept_bad_checksums = true;
  const NmeaReadResult result = ReadNmeaFile(kPath, options);
  const NmeaReport& report = result.report;
  EXPECT_EQ(report.Count(NmeaProblemKind::kBadChecksum), 4);  // still reported
  EXPECT_EQ(report.read.bad_records, 0);
  EXPECT_EQ(report.sentences_decoded, 7);
  ASSERT_EQ(result.stream.attitudes.size(), 4u);
  struct Expected {
    int line;
    double heading_deg, pitch_deg, roll_deg;
    TimeSource source;
    int rmc_line;
    double time_of_day_s;
  };
  const std::vector<Expected> expected = {
      {1, 254.7, -1.7, -12.1, TimeSource::kFollowingEpoch, 2, 11 * 3600 + 27 * 60 + 23.0},
      {3, 253.9, -2.2, -10.7, TimeSource::kPrecedingEpoch, 2, 11 * 3600 + 27 * 60 + 23.0},
      {5, 260.5, -7.5, -9.3, TimeSource::kPrecedingEpoch, 4, 11 * 3600 + 27 * 60 + 42.0},
      {7, 254.3, -3.7, -5.5, TimeSource::kPrecedingEpoch, 6, 11 * 3600 + 28 * 60 + 2.0}};
  const std::int64_t day_ns = DaysFromCivil({2010, 4, 24}) * kNsPerDay;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const GeotaggerAttitude& hpr = result.stream.attitudes[i];
    SCOPED_TRACE(hpr.line);
    EXPECT_EQ(hpr.line, expected[i].line);
    EXPECT_NEAR(DegFromRad(hpr.heading_rad), expected[i].heading_deg, 1e-9);
    EXPECT_NEAR(DegFromRad(hpr.pitch_rad), expected[i].pitch_deg, 1e-9);
    EXPECT_NEAR(DegFromRad(hpr.roll_rad), expected[i].roll_deg, 1e-9);
    EXPECT_EQ(hpr.heading_status, AngleStatus::kNormal);
    EXPECT_EQ(hpr.pitch_status, AngleStatus::kNormal);
    EXPECT_EQ(hpr.roll_status, AngleStatus::kNormal);
    EXPECT_EQ(hpr.time_source, expected[i].source);
    EXPECT_EQ(hpr.time_from_line, expected[i].rmc_line);
    EXPECT_EQ(hpr.time.t_utc_ns,
              day_ns + static_cast<std::int64_t>(expected[i].time_of_day_s) * 1'000'000'000);
  }
  // With the following-epoch rule each PTNTHPR takes the RMC after it (the last has none: line 6).
  options.prefer_following_epoch = true;
  const NmeaReadResult following = ReadNmeaFile(kPath, options);
  const std::vector<int> rmc_lines = {2, 4, 6, 6};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(following.stream.attitudes[i].time_from_line, rmc_lines[i]);
  }
}

}  // namespace
}  // namespace boresight
