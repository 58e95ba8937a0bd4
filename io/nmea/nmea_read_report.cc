#include "io/nmea/nmea_read_report.h"

namespace boresight {

const char* NmeaProblemKindName(NmeaProblemKind kind) {
  switch (kind) {
    case NmeaProblemKind::kGarbage:
      return "garbage";
    case NmeaProblemKind::kCutSentence:
      return "cut sentence";
    case NmeaProblemKind::kBadChecksum:
      return "bad checksum";
    case NmeaProblemKind::kBadField:
      return "bad field";
    case NmeaProblemKind::kNoEpoch:
      return "no epoch";
  }
  return "unknown";
}

int NmeaReport::Count(NmeaProblemKind kind) const {
  int count = 0;
  for (const NmeaProblem& problem : problems) count += problem.kind == kind ? 1 : 0;
  return count;
}

std::vector<int> NmeaReport::Lines(NmeaProblemKind kind) const {
  std::vector<int> lines;
  for (const NmeaProblem& problem : problems) {
    if (problem.kind == kind) lines.push_back(problem.line);
  }
  return lines;
}

}  // namespace boresight
