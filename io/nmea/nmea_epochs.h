// The two time rules of an NMEA stream, applied after all sentences are decoded:
//
// 1. Dates. GGA and PASHR carry only a time of day. Each such record takes the date of the
//    nearest dated sentence (RMC with a date, ZDA) before it in the stream, or, when none comes
//    before it, the first one after it. When its time of day differs from that sentence's by more
//    than 12 h the day is moved by one (a midnight crossing between the two).
// 2. Epochs of time-less sentences (PTNTHPR, HDT, HDM, HDG, GSA, flash lines). They take the full
//    UTC stamp of the epoch sentence before them in the stream (the Solmeta group is RMC, PTNTHPR,
//    GGA, GSA: the group's RMC comes first); a record before the first epoch sentence takes the
//    first one after it. With `prefer_following` the roles swap (for loggers that write the
//    attitude just before its RMC). The epoch sentence is RMC when the stream has a timed RMC,
//    else GGA, else ZDA; a stream with none of them leaves the records without time. With
//    `any_timed_sentence` every sentence with its own time (RMC, GGA, ZDA, PASHR) is an epoch:
//    right for high-rate streams such as an OxTS unit, whose HDT follows the 10 Hz GGA of its
//    own epoch while the 1 Hz RMC of that epoch comes a few lines later.
#pragma once

#include <string>

#include "calib/imu/geotagger_stream.h"

namespace boresight {

struct EpochSummary {
  std::string epoch_sentence;    // "RMC", "GGA", "ZDA" or "" (none)
  int records_without_date = 0;  // records with a time of day but no date found
  int records_without_time = 0;  // time-less records left without an epoch
};

struct EpochRules {
  bool prefer_following = false;    // time-less records take the next epoch, not the last one
  bool any_timed_sentence = false;  // every sentence with its own time is an epoch, not only RMC
};

// Applies rule 1, then rule 2, to the records of *stream (which must be in stream order).
EpochSummary ApplyEpochRules(const EpochRules& rules, GeotaggerStream* stream);

}  // namespace boresight
