#include "io/nmea/nmea_epochs.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "calib/time/civil_time.h"
#include "io/nmea/nmea_fields.h"

namespace boresight {
namespace {

struct LineStamp {
  int line = 0;
  UtcStamp stamp;
};

constexpr double kHalfDayS = 43'200.0;

// The entry to use for a record at `line`: the last one before it, or else the first one after
// it (with prefer_following: the first one after, or else the last one before). Null when empty.
const LineStamp* Neighbour(const std::vector<LineStamp>& sorted, int line, bool prefer_following,
                           bool* is_following) {
  if (sorted.empty()) return nullptr;
  const auto after = std::upper_bound(sorted.begin(), sorted.end(), line,
                                      [](int l, const LineStamp& entry) { return l < entry.line; });
  const bool has_before = after != sorted.begin();
  const bool has_after = after != sorted.end();
  const bool take_following = prefer_following ? has_after : !has_before;
  *is_following = take_following;
  return take_following ? &*after : &*(after - 1);
}

// Gives `stamp` (time of day, no date) the date of `reference`, moved by a day across midnight.
void DateFrom(const UtcStamp& reference, UtcStamp* stamp) {
  std::int64_t day = reference.t_utc_ns / kNsPerDay;
  if (reference.t_utc_ns < 0 && reference.t_utc_ns % kNsPerDay != 0) --day;
  const double difference_s = stamp->time_of_day_s - reference.time_of_day_s;
  if (difference_s < -kHalfDayS) ++day;
  if (difference_s > kHalfDayS) --day;
  *stamp = UtcStampFromDate(CivilFromDays(day), stamp->time_of_day_s);
}

void AssignDate(const std::vector<LineStamp>& dated, int line, UtcStamp* stamp,
                EpochSummary* summary) {
  if (!stamp->has_time_of_day || stamp->has_date) return;
  bool is_following = false;
  const LineStamp* reference = Neighbour(dated, line, false, &is_following);
  if (reference == nullptr) {
    ++summary->records_without_date;
    return;
  }
  DateFrom(reference->stamp, stamp);
}

template <typename Record>
void AttachEpoch(const std::vector<LineStamp>& epochs, bool prefer_following, Record* record,
                 EpochSummary* summary) {
  bool is_following = false;
  const LineStamp* epoch = Neighbour(epochs, record->line, prefer_following, &is_following);
  if (epoch == nullptr) {
    record->time_source = TimeSource::kNone;
    ++summary->records_without_time;
    return;
  }
  record->time = epoch->stamp;
  record->time_source = is_following ? TimeSource::kFollowingEpoch : TimeSource::kPrecedingEpoch;
  record->time_from_line = epoch->line;
  if (!epoch->stamp.has_date) ++summary->records_without_date;
}

}  // namespace

EpochSummary ApplyEpochRules(const EpochRules& rules, GeotaggerStream* stream) {
  const bool prefer_following = rules.prefer_following;
  EpochSummary summary;
  std::vector<LineStamp> dated;
  for (const GeotaggerFix& fix : stream->fixes) {
    if (fix.time.has_date) dated.push_back({fix.line, fix.time});
  }
  for (const GeotaggerZda& zda : stream->zdas) {
    if (zda.time.has_date) dated.push_back({zda.line, zda.time});
  }
  std::sort(dated.begin(), dated.end(),
            [](const LineStamp& a, const LineStamp& b) { return a.line < b.line; });
  for (GeotaggerFix& fix : stream->fixes) AssignDate(dated, fix.line, &fix.time, &summary);
  for (GeotaggerZda& zda : stream->zdas) AssignDate(dated, zda.line, &zda.time, &summary);
  for (GeotaggerAttitude& attitude : stream->attitudes) {
    if (attitude.time_source == TimeSource::kOwn) {
      AssignDate(dated, attitude.line, &attitude.time, &summary);
    }
  }

  std::vector<LineStamp> epochs;
  if (rules.any_timed_sentence) {
    for (const GeotaggerFix& fix : stream->fixes) {
      if (fix.time.has_time_of_day) epochs.push_back({fix.line, fix.time});
    }
    for (const GeotaggerZda& zda : stream->zdas) {
      if (zda.time.has_time_of_day) epochs.push_back({zda.line, zda.time});
    }
    for (const GeotaggerAttitude& attitude : stream->attitudes) {
      if (attitude.time_source == TimeSource::kOwn)
        epochs.push_back({attitude.line, attitude.time});
    }
    std::sort(epochs.begin(), epochs.end(),
              [](const LineStamp& a, const LineStamp& b) { return a.line < b.line; });
    if (!epochs.empty()) summary.epoch_sentence = "any";
  }
  for (const char* name : {"RMC", "GGA"}) {
    if (!epochs.empty()) break;
    for (const GeotaggerFix& fix : stream->fixes) {
      if (fix.sentence == name && fix.time.has_time_of_day) epochs.push_back({fix.line, fix.time});
    }
    if (!epochs.empty()) summary.epoch_sentence = name;
  }
  if (epochs.empty()) {
    for (const GeotaggerZda& zda : stream->zdas) {
      if (zda.time.has_time_of_day) epochs.push_back({zda.line, zda.time});
    }
    if (!epochs.empty()) summary.epoch_sentence = "ZDA";
  }
  for (GeotaggerAttitude& attitude : stream->attitudes) {
    if (attitude.time_source != TimeSource::kOwn) {
      AttachEpoch(epochs, prefer_following, &attitude, &summary);
    }
  }
  for (GeotaggerDop& dop : stream->dops) AttachEpoch(epochs, prefer_following, &dop, &summary);
  for (GeotaggerFlash& flash : stream->flashes) {
    AttachEpoch(epochs, prefer_following, &flash, &summary);
  }
  return summary;
}

}  // namespace boresight
