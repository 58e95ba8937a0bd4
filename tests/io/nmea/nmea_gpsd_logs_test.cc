// The NMEA reader on real receiver logs from gpsd's regression suite (tests/data/nmea/gpsd, see
// PROVENANCE.txt there), compared with gpsd's own decoding in the `.chk` files: JSON lines
// (TPV = time/position/velocity, ATT = attitude) that gpsd printed after each sentence.
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "calib/geometry/angles.h"
#include "calib/time/civil_time.h"
#include "io/nmea/nmea_fields.h"
#include "io/nmea/nmea_reader.h"

namespace boresight {
namespace {

const std::string kDir = std::string(BORESIGHT_TEST_DATA_DIR) + "/nmea/gpsd/";

std::vector<std::string> Lines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << path;
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

// A gpsd report and the log line (1-based) of the sentence it directly follows.
struct GpsdReport {
  int line = 0;
  std::string sentence;
  nlohmann::json json;
};

// Pairs each JSON line of the .chk with the sentence before it; finds that sentence in the log.
std::vector<GpsdReport> GpsdReports(const std::string& log_name) {
  const std::vector<std::string> log = Lines(kDir + log_name);
  const std::vector<std::string> chk = Lines(kDir + log_name + ".chk");
  std::vector<GpsdReport> reports;
  std::size_t cursor = 0;
  int sentence_line = 0;
  std::string sentence;
  bool previous_was_sentence = false;
  for (const std::string& text : chk) {
    if (text.empty()) continue;
    if (text.front() == '{') {
      if (previous_was_sentence)
        reports.push_back({sentence_line, sentence, nlohmann::json::parse(text)});
      previous_was_sentence = false;
      continue;
    }
    while (cursor < log.size() && log[cursor] != text) ++cursor;
    EXPECT_LT(cursor, log.size()) << "chk line not in the log: " << text;
    if (cursor == log.size()) return reports;
    sentence_line = static_cast<int>(++cursor);
    sentence = text;
    previous_was_sentence = true;
  }
  return reports;
}

double TimeOfDayFromIso(const std::string& iso) {  // "2018-09-07T19:39:13.000Z"
  return std::stoi(iso.substr(11, 2)) * 3600.0 + std::stoi(iso.substr(14, 2)) * 60.0 +
         std::stod(iso.substr(17, 6));
}

std::int64_t UtcNsFromIso(const std::string& iso) {
  const CivilDate date{std::stoi(iso.substr(0, 4)), std::stoi(iso.substr(5, 2)),
                       std::stoi(iso.substr(8, 2))};
  return UtcStampFromDate(date, TimeOfDayFromIso(iso)).t_utc_ns;
}

struct Compared {
  int positions = 0;
  int no_fix = 0;
  int gga_without_satellite_count = 0;
  int heights = 0;
  int ellipsoidal_heights = 0;
  int times = 0;
  int dates = 0;
  int speeds = 0;
  int headings = 0;
};

// Compares every TPV that follows a GGA or RMC, and every ATT that follows an HDT, with the
// reader's record of that line. gpsd prints lat/lon with 9 decimals, heights and speeds with 3,
// track with 4: the tolerances are half a unit of the last printed digit.
Compared CompareWithGpsd(const std::string& log_name, const NmeaReadResult& result,
                         bool gpsd_dates_are_real) {
  std::map<int, const GeotaggerFix*> fix_by_line;
  for (const GeotaggerFix& fix : result.stream.fixes) fix_by_line[fix.line] = &fix;
  std::map<int, const GeotaggerAttitude*> attitude_by_line;
  for (const GeotaggerAttitude& attitude : result.stream.attitudes) {
    attitude_by_line[attitude.line] = &attitude;
  }
  Compared compared;
  for (const GpsdReport& report : GpsdReports(log_name)) {
    SCOPED_TRACE(log_name + ":" + std::to_string(report.line) + " " + report.sentence);
    const std::string type = report.json.at("class");
    const bool is_position = report.sentence.find("GGA,") == 3 || report.sentence.find("RMC,") == 3;
    if (type == "TPV" && is_position) {
      if (fix_by_line.count(report.line) != 1) {
        ADD_FAILURE() << "no fix decoded from this line";
        continue;
      }
      const GeotaggerFix& fix = *fix_by_line.at(report.line);
      if (report.json.contains("lat")) {
        EXPECT_NEAR(fix.lat_deg, report.json["lat"].get<double>(), 5e-10);
        EXPECT_NEAR(fix.lon_deg, report.json["lon"].get<double>(), 5e-10);
        ++compared.positions;
      } else if (fix.valid) {
        // gpsd also treats a GGA without a satellite count as no fix; the reader keeps it when it
        // has a quality and a position (counted, so each log states how often this happens).
        EXPECT_EQ(fix.sentence, "GGA");
        EXPECT_EQ(fix.num_satellites, -1);
        ++compared.gga_without_satellite_count;
      } else {
        ++compared.no_fix;
      }
      if (fix.sentence == "GGA" && report.json.contains("altMSL")) {
        EXPECT_NEAR(fix.h_msl_m, report.json["altMSL"].get<double>(), 5e-4);
        ++compared.heights;
        if (!std::isnan(fix.geoid_separation_m)) {
          EXPECT_NEAR(fix.geoid_separation_m, report.json["geoidSep"].get<double>(), 5e-4);
          EXPECT_NEAR(fix.h_ellipsoid_m, report.json["altHAE"].get<double>(), 5e-4);
          ++compared.ellipsoidal_heights;
        } else {
          EXPECT_TRUE(std::isnan(fix.h_ellipsoid_m));  // gpsd used its own geoid model here
        }
      }
      if (report.json.contains("time") && fix.time.has_time_of_day) {
        const std::string iso = report.json["time"];
        EXPECT_NEAR(fix.time.time_of_day_s, TimeOfDayFromIso(iso), 1e-6);
        ++compared.times;
        if (gpsd_dates_are_real) {
          EXPECT_EQ(fix.time.t_utc_ns, UtcNsFromIso(iso));
          ++compared.dates;
        }
      }
      if (fix.sentence == "RMC" && report.json.contains("speed")) {
        EXPECT_NEAR(fix.ground_speed_m_s, report.json["speed"].get<double>(), 5e-4);
        EXPECT_NEAR(DegFromRad(fix.course_over_ground_rad), report.json["track"].get<double>(),
                    5e-5);
        ++compared.speeds;
      }
    }
    if (type == "ATT" && report.sentence.find("HDT,") == 3) {
      if (attitude_by_line.count(report.line) != 1) {
        ADD_FAILURE() << "no heading decoded from this line";
        continue;
      }
      EXPECT_NEAR(DegFromRad(attitude_by_line.at(report.line)->heading_rad),
                  report.json["heading"].get<double>(), 5e-4);
      ++compared.headings;
    }
  }
  return compared;
}

void ExpectClean(const NmeaReport& report) {
  EXPECT_TRUE(report.problems.empty());
  EXPECT_EQ(report.read.bad_records, 0);
  EXPECT_EQ(report.read.bytes_skipped, 0);
  EXPECT_FALSE(report.read.truncated_tail);
}

TEST(NmeaGpsdLogsTest, OxtsRst39PashrGgaRmcHdtZda) {
  const NmeaReadResult result = ReadNmeaFile(kDir + "rst39.log");
  const NmeaReport& report = result.report;
  ExpectClean(report);
  EXPECT_EQ(report.lines, 158);
  EXPECT_EQ(report.comment_lines, 6);
  const std::map<std::string, std::int64_t> counts = {
      {"PASHR", 100}, {"GGA", 40}, {"RMC", 4}, {"HDT", 4}, {"ZDA", 4}};
  EXPECT_EQ(report.read.messages_by_name, counts);
  EXPECT_EQ(report.sentences_decoded, 152);
  EXPECT_TRUE(report.not_decoded_by_type.empty());
  EXPECT_EQ(result.stream.fixes.size(), 44u);
  EXPECT_EQ(result.stream.attitudes.size(), 104u);
  EXPECT_EQ(result.stream.zdas.size(), 4u);

  // gpsd prints the year 2033 for this log (an artefact of its test harness), so only the time
  // of day is compared with it; the date is the RMC's, 2014-02-19.
  const Compared compared = CompareWithGpsd("rst39.log", result, false);
  EXPECT_EQ(compared.headings, 4);
  EXPECT_GE(compared.positions, 40);
  EXPECT_GE(compared.heights, 36);
  EXPECT_GE(compared.times, 40);
  EXPECT_GE(compared.speeds, 4);
  EXPECT_EQ(compared.gga_without_satellite_count, 0);

  // The first PASHR (line 7) comes before any dated sentence: it takes the date of the RMC after
  // it.
  const GeotaggerAttitude& first = result.stream.attitudes.front();
  EXPECT_EQ(first.sentence, "PASHR");
  EXPECT_EQ(first.line, 7);
  EXPECT_EQ(first.time_source, TimeSource::kOwn);
  EXPECT_EQ(first.time.t_utc_ns, 1'392'842'492'000'000'000);  // 2014-02-19T20:41:32Z
  EXPECT_NEAR(DegFromRad(first.heading_rad), 10.51, 1e-9);
  EXPECT_NEAR(DegFromRad(first.roll_rad), 0.39, 1e-9);
  EXPECT_NEAR(DegFromRad(first.pitch_rad), -0.79, 1e-9);
  EXPECT_NEAR(DegFromRad(first.heading_sigma_rad), 0.555, 1e-9);
  for (const GeotaggerZda& zda : result.stream.zdas) {
    EXPECT_EQ(CivilFromDays(zda.time.t_utc_ns / kNsPerDay).day, 19);
  }
}

TEST(NmeaGpsdLogsTest, Rst39HdtEpochRules) {
  // Line 43 `$GPHDT,25.50,T` follows the GGA of 20:41:33.00 (line 42) and precedes the RMC of
  // that second (line 46); the PASHR of 20:41:33.000 (line 45) has the same heading 25.50.
  auto hdt_at_line_43 = [](const NmeaReadResult& result) {
    for (const GeotaggerAttitude& attitude : result.stream.attitudes) {
      if (attitude.line == 43) return attitude;
    }
    ADD_FAILURE() << "no record at line 43";
    return GeotaggerAttitude();
  };
  NmeaReadOptions options;
  // Default (RMC epochs): the RMC before it, line 8, one second early.
  GeotaggerAttitude hdt = hdt_at_line_43(ReadNmeaFile(kDir + "rst39.log", options));
  EXPECT_EQ(hdt.sentence, "HDT");
  EXPECT_EQ(hdt.time_from_line, 8);
  EXPECT_DOUBLE_EQ(hdt.time.time_of_day_s, 20 * 3600 + 41 * 60 + 32.0);
  // The next RMC, line 46.
  options.prefer_following_epoch = true;
  hdt = hdt_at_line_43(ReadNmeaFile(kDir + "rst39.log", options));
  EXPECT_EQ(hdt.time_from_line, 46);
  EXPECT_DOUBLE_EQ(hdt.time.time_of_day_s, 20 * 3600 + 41 * 60 + 33.0);
  // Any timed sentence: the GGA of line 42, the epoch the heading belongs to.
  options.prefer_following_epoch = false;
  options.epoch_from_any_timed_sentence = true;
  const NmeaReadResult any = ReadNmeaFile(kDir + "rst39.log", options);
  EXPECT_EQ(any.report.epoch_sentence, "any");
  hdt = hdt_at_line_43(any);
  EXPECT_EQ(hdt.time_from_line, 42);
  EXPECT_EQ(hdt.time.t_utc_ns, 1'392'842'493'000'000'000);
}

TEST(NmeaGpsdLogsTest, HemisphereHdtGgaZdaWithEmptyFields) {
  const NmeaReadResult result = ReadNmeaFile(kDir + "hemi.log");
  const NmeaReport& report = result.report;
  ExpectClean(report);
  EXPECT_EQ(report.lines, 755);
  const std::map<std::string, std::int64_t> counts = {
      {"HDT", 215}, {"GGA", 215}, {"VTG", 215}, {"ZDA", 108}};
  EXPECT_EQ(report.read.messages_by_name, counts);
  EXPECT_EQ(report.not_decoded_by_type.at("VTG"), 215);
  EXPECT_EQ(report.epoch_sentence, "GGA");  // no RMC in this log
  int headings = 0;
  for (const GeotaggerAttitude& attitude : result.stream.attitudes) {
    headings += std::isnan(attitude.heading_rad) ? 0 : 1;
  }
  EXPECT_EQ(headings, 4);  // 211 of the 215 HDT are empty: no heading solution
  int valid = 0;
  for (const GeotaggerFix& fix : result.stream.fixes) valid += fix.valid ? 1 : 0;
  EXPECT_GT(valid, 0);
  EXPECT_LT(valid, 215);
  // gpsd's dates come from the ZDA here, and they are real: compare full UTC times.
  const Compared compared = CompareWithGpsd("hemi.log", result, true);
  EXPECT_EQ(compared.headings, 4);
  EXPECT_GT(compared.no_fix, 0);
  EXPECT_GT(compared.positions, 0);
  EXPECT_GT(compared.dates, 0);
  EXPECT_EQ(compared.gga_without_satellite_count, 0);
}

TEST(NmeaGpsdLogsTest, SaabR4WithAisAndProprietarySentences) {
  const NmeaReadResult result = ReadNmeaFile(kDir + "saab-r4.log");
  const NmeaReport& report = result.report;
  ExpectClean(report);
  EXPECT_EQ(report.lines, 127);
  EXPECT_EQ(report.empty_lines, 1);
  EXPECT_EQ(report.comment_lines, 4);
  const std::map<std::string, std::int64_t> counts = {
      {"VDM", 2},  {"PFEC", 12}, {"VDO", 12}, {"ZDA", 12}, {"GLL", 12}, {"GGA", 12},
      {"VTG", 12}, {"RMC", 12},  {"DTM", 12}, {"HDT", 12}, {"ROT", 12}};
  EXPECT_EQ(report.read.messages_by_name, counts);
  EXPECT_EQ(report.talkers.at("HE"), 24);
  EXPECT_EQ(report.talkers.at("AI"), 14);
  ASSERT_EQ(result.stream.attitudes.size(), 12u);
  EXPECT_NEAR(DegFromRad(result.stream.attitudes.front().heading_rad), 4.0, 1e-12);
  EXPECT_EQ(result.stream.zdas.front().local_zone_minutes, 60);
  // gpsd prints the year 2031 here (test-harness artefact): time of day only.
  const Compared compared = CompareWithGpsd("saab-r4.log", result, false);
  EXPECT_EQ(compared.gga_without_satellite_count, 1);  // the one GGA gpsd reports on
  EXPECT_GE(compared.speeds, 11);
  EXPECT_GE(compared.times, 11);
}

TEST(NmeaGpsdLogsTest, BandGZeusLongTrackWithHdgAndGeoidSeparation) {
  const NmeaReadResult result = ReadNmeaFile(kDir + "bundg_zeus_9.log");
  const NmeaReport& report = result.report;
  ExpectClean(report);
  EXPECT_EQ(report.lines, 5007);
  EXPECT_EQ(report.read.messages_by_name.at("HDG"), 1457);
  EXPECT_EQ(report.read.messages_by_name.at("GGA"), 138);
  EXPECT_EQ(report.read.messages_by_name.at("RMC"), 146);
  EXPECT_EQ(report.read.messages_by_name.at("GSA"), 144);
  EXPECT_EQ(report.read.messages_by_name.at("ZDA"), 154);
  EXPECT_EQ(report.read.messages_by_name.at("GSV"), 436);
  EXPECT_EQ(result.stream.attitudes.size(), 1457u);
  EXPECT_EQ(result.stream.dops.size(), 144u);
  for (const GeotaggerAttitude& hdg : result.stream.attitudes) {
    EXPECT_NEAR(DegFromRad(hdg.variation_rad), 1.3, 1e-9);
  }
  // gpsd reports its TPVs for this log after other sentences (depth, wind), never directly after
  // a GGA or RMC, so its .chk (1 MB) is not compared and not copied; decoded values are checked
  // on lines of this log in nmea_sentences_test.cc.
  const GeotaggerFix& first_gga = result.stream.fixes.front();
  EXPECT_EQ(first_gga.line, 23);
  EXPECT_DOUBLE_EQ(first_gga.h_ellipsoid_m, -4.0 + 46.8);
}

}  // namespace
}  // namespace boresight
