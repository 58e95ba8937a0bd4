#include "calib/time/leap_seconds.h"

#include <array>
#include <stdexcept>
#include <string>

#include "calib/time/gps_time.h"

namespace boresight {
namespace {

// IERS Bulletin C history, restated as GPS - UTC (= TAI - UTC - 19 s).
constexpr std::array<LeapSecondStep, 19> kSteps = {{
    {{1980, 1, 6}, 0},  {{1981, 7, 1}, 1},  {{1982, 7, 1}, 2},  {{1983, 7, 1}, 3},
    {{1985, 7, 1}, 4},  {{1988, 1, 1}, 5},  {{1990, 1, 1}, 6},  {{1991, 1, 1}, 7},
    {{1992, 7, 1}, 8},  {{1993, 7, 1}, 9},  {{1994, 7, 1}, 10}, {{1996, 1, 1}, 11},
    {{1997, 7, 1}, 12}, {{1999, 1, 1}, 13}, {{2006, 1, 1}, 14}, {{2009, 1, 1}, 15},
    {{2012, 7, 1}, 16}, {{2015, 7, 1}, 17}, {{2017, 1, 1}, 18},
}};

std::int64_t StepStartUtcNs(const LeapSecondStep& step) {
  return DaysFromCivil(step.utc_date) * kSecondsPerDay * kNsPerSecond;
}

}  // namespace

std::span<const LeapSecondStep> LeapSecondSteps() { return kSteps; }

int GpsMinusUtcSeconds(std::int64_t t_utc_ns) {
  if (t_utc_ns < kGpsEpochUtcNs) {
    throw std::out_of_range("GPS - UTC: UTC time " + std::to_string(t_utc_ns) +
                            " ns is before the GPS epoch 1980-01-06");
  }
  int value = 0;
  for (const LeapSecondStep& step : kSteps) {
    if (StepStartUtcNs(step) > t_utc_ns) break;
    value = step.gps_minus_utc_s;
  }
  return value;
}

int GpsMinusUtcSecondsAtGpsTime(std::int64_t t_gps_ns) {
  if (t_gps_ns < 0) {
    throw std::out_of_range("GPS - UTC: GPS time " + std::to_string(t_gps_ns) +
                            " ns is before the GPS epoch");
  }
  // The step of value v starts at UTC u, i.e. at GPS time u + v (counted from 1970 like UTC);
  // the GPS second before it is the inserted 23:59:60, still counted with the old value.
  const std::int64_t t_gps_posix_ns = t_gps_ns + kGpsEpochUtcNs;
  int value = 0;
  for (const LeapSecondStep& step : kSteps) {
    const std::int64_t start_ns = StepStartUtcNs(step) + step.gps_minus_utc_s * kNsPerSecond;
    if (start_ns > t_gps_posix_ns) break;
    value = step.gps_minus_utc_s;
  }
  return value;
}

}  // namespace boresight
