// What the NMEA reader found wrong in a stream and what it did about it: every skipped or
// rejected line is listed with its 1-based line number and byte offset, and counted by kind.
// The generic ReadReport (calib/imu/sensor_log.h) is filled too; NmeaReport adds the per-line
// problem list and the NMEA-specific counts that ReadReport has no field for.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "calib/imu/sensor_log.h"

namespace boresight {

enum class NmeaProblemKind {
  kGarbage,      // bytes outside printable ASCII (binary garbage): skipped
  kCutSentence,  // text that is no whole sentence (no `*HH` end, or no `$` start): skipped
  kBadChecksum,  // checksum differs: rejected, or kept when the option accepts bad checksums
  kBadField,     // checksum fine but a field is invalid: sentence rejected
  kNoEpoch,      // a time-less record for which the stream has no epoch sentence: kept, no time
};

// "garbage", "cut sentence", "bad checksum", "bad field", "no epoch".
const char* NmeaProblemKindName(NmeaProblemKind kind);

struct NmeaProblem {
  NmeaProblemKind kind = NmeaProblemKind::kGarbage;
  int line = 0;                  // 1-based line number
  std::int64_t byte_offset = 0;  // offset of the offending text from the start of the stream
  std::int64_t bytes = 0;        // length of the skipped or rejected text
  bool kept = false;             // true only for bad checksums accepted by option
  std::string detail;            // what is wrong, e.g. "checksum 6E given, 69 computed"
};

struct NmeaReport {
  ReadReport read;            // source, bytes, records, bad records, counts by sentence, warnings
  int lines = 0;              // lines in the stream (a last line without newline counts)
  int empty_lines = 0;        // blank lines, ignored
  int comment_lines = 0;      // lines starting with '#' (gpsd test-log comments), ignored
  int flash_lines = 0;        // Solmeta `flash` lines (photo events)
  int sentences_decoded = 0;  // sentences turned into records
  std::map<std::string, int> talkers;              // framed sentences per talker id
  std::map<std::string, int> not_decoded_by_type;  // valid sentences of types not decoded
  std::string epoch_sentence;         // "RMC", "GGA", "ZDA", "any" or "" (nmea_epochs.h)
  std::vector<NmeaProblem> problems;  // in stream order

  // Problems of one kind, and their line numbers.
  [[nodiscard]] int Count(NmeaProblemKind kind) const;
  [[nodiscard]] std::vector<int> Lines(NmeaProblemKind kind) const;
};

}  // namespace boresight
