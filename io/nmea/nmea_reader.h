// Reader of NMEA 0183 text streams (the Solmeta Geotagger log and other GNSS / attitude loggers):
// GGA, RMC, ZDA, GSA, PTNTHPR, PASHR (attitude variant), HDT, HDM, HDG and Solmeta `flash` lines
// into a GeotaggerStream (calib/imu/geotagger_stream.h), with an NmeaReport of everything that
// was skipped or rejected (nmea_read_report.h).
//
// Lines end in LF or CRLF. Each sentence's checksum is verified; empty fields are missing values.
// Binary garbage and cut sentences are skipped and reported with line and byte offset; several
// sentences run together on one line (a cut sentence followed by the next) are split at each `$`.
// Dates and the times of time-less sentences follow nmea_epochs.h. Clock: UTC; units in names.
#pragma once

#include <filesystem>
#include <istream>
#include <string>
#include <string_view>

#include "calib/imu/geotagger_stream.h"
#include "io/nmea/nmea_read_report.h"

namespace boresight {

struct NmeaReadOptions {
  bool accept_bad_checksums = false;    // keep sentences whose checksum is wrong (still reported)
  bool prefer_following_epoch = false;  // time-less sentences take the next epoch, not the last
  bool epoch_from_any_timed_sentence = false;  // any timed sentence is an epoch, not only RMC
  bool hash_lines_are_comments = true;  // lines starting with '#' are comments (gpsd test logs)
  int max_warnings = 100;               // per-problem lines in report.read.warnings (all are in
                                        // report.problems); a summary line per kind is extra
};

struct NmeaReadResult {
  GeotaggerStream stream;
  NmeaReport report;
};

// Reads the bytes of a whole stream; `source` names it in the report and in errors.
// Throws InputError (line 0) when the stream holds no valid sentence and no flash line at all.
NmeaReadResult ReadNmea(std::string_view bytes, const std::string& source,
                        const NmeaReadOptions& options = {});

// Reads `in` to its end, then as above. Throws InputError when the stream cannot be read.
NmeaReadResult ReadNmea(std::istream& in, const std::string& source,
                        const NmeaReadOptions& options = {});

// Opens and reads a file (source = the path as given).
NmeaReadResult ReadNmeaFile(const std::filesystem::path& path, const NmeaReadOptions& options = {});

}  // namespace boresight
