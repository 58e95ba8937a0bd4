#include "io/nmea/nmea_reader.h"

#include <cmath>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "../expect_input_error.h"
#include "calib/geometry/angles.h"
#include "calib/time/civil_time.h"
#include "io/nmea/nmea_fields.h"
#include "io/nmea/nmea_sentence.h"

namespace boresight {
namespace {

std::string Line(const std::string& body) { return WithNmeaChecksum(body) + "\r\n"; }

// One Solmeta Geotagger group: RMC at 09:14:44, PTNTHPR, GGA at 09:14:43 (one second earlier,
// as the device writes them), GSA.
std::string SolmetaGroup(int second) {
  const std::string rmc_time = "0914" + std::to_string(second) + ".00";
  const std::string gga_time = "0914" + std::to_string(second - 1) + ".00";
  return Line("GPRMC," + rmc_time + ",A,5251.72674,N,00226.30992,W,2.129,90.25,061017,,,D") +
         "$PTNTHPR,85.2,N,19.5,N,-2.6,N*1F\r\n" +
         Line("GPGGA," + gga_time +
              ",5251.72691,N,00226.31152,W,6,12,0.75,99.5,M,48.7,M,0000,0000") +
         "$GPGSA,A,3,27,16,08,21,26,07,10,18,11,30,,,1.07,0.75,0.77*07\r\n";
}

double Seconds(int h, int m, double s) { return h * 3600.0 + m * 60.0 + s; }

TEST(NmeaReaderTest, SolmetaGroupsKeepTheirOwnSecondsAndAttachHprToTheRmc) {
  const std::string text = SolmetaGroup(44) + "flash\r\n" + SolmetaGroup(45);
  const NmeaReadResult result = ReadNmea(text, "solmeta.log");
  const GeotaggerStream& stream = result.stream;
  ASSERT_EQ(stream.fixes.size(), 4u);
  EXPECT_EQ(stream.fixes[0].sentence, "RMC");
  EXPECT_DOUBLE_EQ(stream.fixes[0].time.time_of_day_s, Seconds(9, 14, 44));
  EXPECT_EQ(stream.fixes[1].sentence, "GGA");
  EXPECT_DOUBLE_EQ(stream.fixes[1].time.time_of_day_s, Seconds(9, 14, 43));
  // GGA takes its date from the RMC: 2017-10-06.
  ASSERT_TRUE(stream.fixes[1].time.has_date);
  EXPECT_EQ(stream.fixes[1].time.t_utc_ns,
            (DaysFromCivil({2017, 10, 6}) * 86400 + 9 * 3600 + 14 * 60 + 43) * 1'000'000'000LL);
  EXPECT_DOUBLE_EQ(stream.fixes[1].h_ellipsoid_m, 99.5 + 48.7);

  ASSERT_EQ(stream.attitudes.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const GeotaggerAttitude& hpr = stream.attitudes[i];
    EXPECT_EQ(hpr.time_source, TimeSource::kPrecedingEpoch);
    EXPECT_EQ(hpr.time_from_line, stream.fixes[2 * i].line);
    EXPECT_EQ(hpr.time.t_utc_ns, stream.fixes[2 * i].time.t_utc_ns);
    EXPECT_NEAR(hpr.pitch_rad, RadFromDeg(19.5), 1e-12);
  }
  EXPECT_EQ(stream.attitudes[0].line, 2);
  EXPECT_EQ(stream.attitudes[1].line, 7);

  ASSERT_EQ(stream.flashes.size(), 1u);
  EXPECT_EQ(stream.flashes[0].line, 5);
  EXPECT_EQ(stream.flashes[0].time_source, TimeSource::kPrecedingEpoch);
  EXPECT_EQ(stream.flashes[0].time_from_line, 1);
  EXPECT_DOUBLE_EQ(stream.flashes[0].time.time_of_day_s, Seconds(9, 14, 44));
  ASSERT_EQ(stream.dops.size(), 2u);
  EXPECT_EQ(stream.dops[1].time_from_line, 6);

  const NmeaReport& report = result.report;
  EXPECT_EQ(report.lines, 9);
  EXPECT_EQ(report.flash_lines, 1);
  EXPECT_EQ(report.sentences_decoded, 8);
  EXPECT_EQ(report.read.records_read, 9);
  EXPECT_EQ(report.epoch_sentence, "RMC");
  EXPECT_TRUE(report.problems.empty());
  EXPECT_EQ(report.read.bad_records, 0);
  EXPECT_EQ(report.read.messages_by_name.at("PTNTHPR"), 2);
  EXPECT_EQ(report.talkers.at("GP"), 6);
  EXPECT_EQ(report.talkers.at("PTNT"), 2);
}

TEST(NmeaReaderTest, PreferFollowingEpochOption) {
  const std::string text = "$PTNTHPR,85.2,N,19.5,N,-2.6,N*1F\n" + SolmetaGroup(44);
  NmeaReadOptions options;
  // Default: no RMC before line 1, so the first HPR takes the following RMC (line 2); the second
  // (line 3) takes the preceding RMC (line 2) too.
  NmeaReadResult result = ReadNmea(text, "s.log", options);
  ASSERT_EQ(result.stream.attitudes.size(), 2u);
  EXPECT_EQ(result.stream.attitudes[0].time_source, TimeSource::kFollowingEpoch);
  EXPECT_EQ(result.stream.attitudes[0].time_from_line, 2);
  EXPECT_EQ(result.stream.attitudes[1].time_source, TimeSource::kPrecedingEpoch);
  EXPECT_EQ(result.stream.attitudes[1].time_from_line, 2);
  // Following: the first takes line 2; the second has none after it and falls back to line 2.
  options.prefer_following_epoch = true;
  result = ReadNmea(text + SolmetaGroup(45), "s.log", options);
  ASSERT_EQ(result.stream.attitudes.size(), 3u);
  EXPECT_EQ(result.stream.attitudes[0].time_from_line, 2);
  EXPECT_EQ(result.stream.attitudes[1].time_source, TimeSource::kFollowingEpoch);
  EXPECT_EQ(result.stream.attitudes[1].time_from_line, 6);
  EXPECT_EQ(result.stream.attitudes[2].time_source, TimeSource::kPrecedingEpoch);
  EXPECT_EQ(result.stream.attitudes[2].time_from_line, 6);
}

TEST(NmeaReaderTest, BinaryGarbageIsSkippedAndCountedWithLineAndOffset) {
  const std::string garbage("\x01\xfe\x00\x80\xff\x13", 6);
  const std::string first = SolmetaGroup(44);
  // Garbage instead of a flash line (the Geotagger Pro 2 bug), then garbage glued in front of a
  // sentence without a newline between them.
  const std::string text = first + garbage + "\n" + garbage + SolmetaGroup(45);
  const NmeaReadResult result = ReadNmea(text, "pro2.log");
  EXPECT_EQ(result.stream.fixes.size(), 4u);
  EXPECT_EQ(result.stream.attitudes.size(), 2u);
  const NmeaReport& report = result.report;
  ASSERT_EQ(report.Count(NmeaProblemKind::kGarbage), 2);
  EXPECT_EQ(report.Lines(NmeaProblemKind::kGarbage), (std::vector<int>{5, 6}));
  EXPECT_EQ(report.problems[0].byte_offset, static_cast<std::int64_t>(first.size()));
  EXPECT_EQ(report.problems[0].bytes, 6);
  EXPECT_EQ(report.problems[1].byte_offset, static_cast<std::int64_t>(first.size() + 7));
  EXPECT_EQ(report.read.bad_records, 2);
  EXPECT_EQ(report.read.bytes_skipped, 12);
  EXPECT_EQ(report.read.bytes_read, static_cast<std::int64_t>(text.size()));
  EXPECT_NE(report.read.warnings.front().find("pro2.log:5 (byte"), std::string::npos);
}

TEST(NmeaReaderTest, CutLinesAreSkippedAndCounted) {
  const std::string whole = Line("GPHDT,274.07,T");
  const std::string text = Line("GPRMC,120000,A,5000.0,N,00800.0,E,0,0,010120,,") +
                           "$GPGGA,120000,5000.0,N,008\n" +    // line 2: cut, no *HH
                           "00.0,E,1,8,1.0,100,M,,M,,*51\n" +  // line 3: cut head
                           "$GPHDT,274.0" + whole +            // line 4: two run together
                           "$GPGGA,120001,5000.1,N,00800.1";   // line 5: truncated tail
  const NmeaReadResult result = ReadNmea(text, "cut.log");
  const NmeaReport& report = result.report;
  EXPECT_EQ(report.lines, 5);
  EXPECT_EQ(report.Lines(NmeaProblemKind::kCutSentence), (std::vector<int>{2, 3, 4, 5}));
  EXPECT_EQ(result.stream.fixes.size(), 1u);
  ASSERT_EQ(result.stream.attitudes.size(), 1u);
  EXPECT_EQ(result.stream.attitudes[0].line, 4);
  EXPECT_NEAR(result.stream.attitudes[0].heading_rad, RadFromDeg(274.07), 1e-12);
  EXPECT_TRUE(report.read.truncated_tail);
  EXPECT_EQ(report.read.truncated_tail_offset,
            static_cast<std::int64_t>(text.rfind("$GPGGA,120001")));
  EXPECT_EQ(report.read.bad_records, 4);
}

TEST(NmeaReaderTest, MissingFieldsAreMissingAndBadFieldsReject) {
  const std::string text = Line("GPRMC,120000,A,5000.0,N,00800.0,E,,,010120,,") +
                           Line("GPGGA,120000,5000.0,N,00800.0,E,1,,,,M,,M,,") +
                           Line("GPGGA,120001,50x0.0,N,00800.0,E,1,8,1.0,100,M,,M,,") +
                           Line("PTNTHPR,,,,,,");
  const NmeaReadResult result = ReadNmea(text, "missing.log");
  ASSERT_EQ(result.stream.fixes.size(), 2u);
  EXPECT_TRUE(std::isnan(result.stream.fixes[0].ground_speed_m_s));
  EXPECT_TRUE(std::isnan(result.stream.fixes[0].course_over_ground_rad));
  EXPECT_TRUE(result.stream.fixes[0].valid);
  EXPECT_EQ(result.stream.fixes[1].num_satellites, -1);
  EXPECT_TRUE(std::isnan(result.stream.fixes[1].h_msl_m));
  ASSERT_EQ(result.stream.attitudes.size(), 1u);
  EXPECT_TRUE(std::isnan(result.stream.attitudes[0].heading_rad));
  EXPECT_EQ(result.stream.attitudes[0].heading_status, AngleStatus::kMissing);
  const NmeaReport& report = result.report;
  ASSERT_EQ(report.Count(NmeaProblemKind::kBadField), 1);
  EXPECT_EQ(report.problems[0].line, 3);
  EXPECT_NE(report.problems[0].detail.find("GPGGA field 2"), std::string::npos)
      << report.problems[0].detail;
  EXPECT_EQ(report.read.messages_by_name.at("GGA"), 2);  // framed, one of them rejected
  EXPECT_EQ(report.sentences_decoded, 3);
}

TEST(NmeaReaderTest, BadChecksumsRejectedOrAcceptedByOption) {
  const std::string text = Line("GPRMC,120000,A,5000.0,N,00800.0,E,0,0,010120,,") +
                           "$GPHDT,274.07,T*04\n";  // correct is 03
  NmeaReadResult result = ReadNmea(text, "cs.log");
  EXPECT_TRUE(result.stream.attitudes.empty());
  ASSERT_EQ(result.report.Count(NmeaProblemKind::kBadChecksum), 1);
  EXPECT_FALSE(result.report.problems[0].kept);
  EXPECT_NE(result.report.problems[0].detail.find("checksum 04 given, 03 computed"),
            std::string::npos);
  EXPECT_EQ(result.report.read.bad_records, 1);
  NmeaReadOptions options;
  options.accept_bad_checksums = true;
  result = ReadNmea(text, "cs.log", options);
  ASSERT_EQ(result.stream.attitudes.size(), 1u);
  ASSERT_EQ(result.report.Count(NmeaProblemKind::kBadChecksum), 1);
  EXPECT_TRUE(result.report.problems[0].kept);
  EXPECT_EQ(result.report.read.bad_records, 0);
}

TEST(NmeaReaderTest, DatesCrossMidnight) {
  // GGA at 23:59:59 before an RMC at 00:00:00 of 2020-01-02: the GGA belongs to 2020-01-01.
  const std::string text = Line("GPGGA,235959,5000.0,N,00800.0,E,1,8,1.0,100,M,47,M,,") +
                           Line("GPRMC,000000,A,5000.0,N,00800.0,E,0,0,020120,,") +
                           Line("GPGGA,000001,5000.0,N,00800.0,E,1,8,1.0,100,M,47,M,,");
  const NmeaReadResult result = ReadNmea(text, "midnight.log");
  ASSERT_EQ(result.stream.fixes.size(), 3u);
  const std::int64_t day_ns = DaysFromCivil({2020, 1, 2}) * kNsPerDay;
  EXPECT_EQ(result.stream.fixes[0].time.t_utc_ns, day_ns - 1'000'000'000);
  EXPECT_EQ(result.stream.fixes[1].time.t_utc_ns, day_ns);
  EXPECT_EQ(result.stream.fixes[2].time.t_utc_ns, day_ns + 1'000'000'000);
}

TEST(NmeaReaderTest, TalkerIdsAreAllAccepted) {
  std::string text;
  for (const char* talker : {"GP", "GN", "GL", "GA", "BD", "II", "HE", "IN"}) {
    text += Line(std::string(talker) + "HDT,10.0,T");
  }
  const NmeaReadResult result = ReadNmea(text, "talkers.log");
  EXPECT_EQ(result.stream.attitudes.size(), 8u);
  EXPECT_EQ(result.report.talkers.size(), 8u);
  EXPECT_EQ(result.report.read.messages_by_name.at("HDT"), 8);
  // No RMC, GGA or ZDA: the headings have no time, each reported.
  EXPECT_EQ(result.report.epoch_sentence, "");
  EXPECT_EQ(result.report.Count(NmeaProblemKind::kNoEpoch), 8);
  EXPECT_EQ(result.stream.attitudes[0].time_source, TimeSource::kNone);
  EXPECT_EQ(result.report.read.bad_records, 0);
}

TEST(NmeaReaderTest, OtherPashrFamilyAndUnknownSentencesAreCountedNotDecoded) {
  const std::string text = Line("PASHR,POS,0,5,204132.00,4205.73,N,08802.04,W,221.9") +
                           Line("GPVTG,237.64,T,252.28,M,0.02,N,0.04,K,A") + "# a comment\n\n";
  const NmeaReadResult result = ReadNmea(text, "other.log");
  EXPECT_TRUE(result.stream.attitudes.empty());
  EXPECT_EQ(result.report.not_decoded_by_type.at("PASHR,POS"), 1);
  EXPECT_EQ(result.report.not_decoded_by_type.at("VTG"), 1);
  EXPECT_EQ(result.report.comment_lines, 1);
  EXPECT_EQ(result.report.empty_lines, 1);
  EXPECT_EQ(result.report.sentences_decoded, 0);
  bool warned = false;
  for (const std::string& warning : result.report.read.warnings) {
    warned =
        warned || warning.find("1 PASHR,POS sentences valid but not decoded") != std::string::npos;
  }
  EXPECT_TRUE(warned);
}

TEST(NmeaReaderTest, StreamWithoutAnyValidSentenceThrows) {
  EXPECT_TRUE(ThrowsInputError([] { ReadNmea(std::string_view(""), "empty.log"); }, "empty.log", 0,
                               "", "no valid NMEA sentence"));
  EXPECT_TRUE(
      ThrowsInputError([] { ReadNmea(std::string_view("$GPHDT,274.07,T*04\nhello\n"), "bad.log"); },
                       "bad.log", 0, "", "1 bad checksums"));
}

TEST(NmeaReaderTest, IstreamOverloadReadsTheSame) {
  std::istringstream in(SolmetaGroup(44));
  const NmeaReadResult result = ReadNmea(in, "in.log");
  EXPECT_EQ(result.stream.fixes.size(), 2u);
  EXPECT_EQ(result.report.read.source, "in.log");
}

}  // namespace
}  // namespace boresight
