// Collects the warnings of one ULog read into its ReadReport without flooding it: the first
// `max_per_kind` warnings of each kind are kept word for word, the others are counted and
// summarised by Finish(), so that no problem goes unreported. No frames or units.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "calib/imu/sensor_log.h"

namespace boresight::ulog {

class WarningSink {
 public:
  // Warnings go to report->warnings; report must outlive the sink.
  WarningSink(ReadReport* report, int max_per_kind);

  // Adds a warning `text` (which names the offset) of the given kind ("dropout", "resync", ...).
  void Add(const std::string& kind, const std::string& text);
  // Appends, for every kind with more than max_per_kind warnings, one line
  // "<kind>: <n> more warnings of this kind not listed". Call once, at the end.
  void Finish();
  // Warnings of a kind so far (listed or not).
  [[nodiscard]] std::int64_t Count(const std::string& kind) const;

 private:
  ReadReport* report_;
  int max_per_kind_;
  std::map<std::string, std::int64_t> counts_;
};

}  // namespace boresight::ulog
