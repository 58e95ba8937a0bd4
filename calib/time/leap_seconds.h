// The leap-second table: GPS - UTC in whole seconds since the GPS epoch (1980-01-06T00:00:00
// UTC, when GPS - UTC was 0). GPS time has no leap seconds; UTC inserted one at the end of each
// step's previous day (23:59:60), so GPS - UTC grew by one second at 00:00:00 UTC of each date.
//
// Clocks: `t_utc_ns` is nanoseconds since 1970-01-01T00:00:00 UTC in POSIX counting (86400 s per
// day); `t_gps_ns` is nanoseconds of GPS time since the GPS epoch. GPS - UTC = TAI - UTC - 19 s.
// The table ends with the step of 2017-01-01 (18 s); no leap second has been inserted since, and
// every later time gets 18 s until the table is extended.
#pragma once

#include <cstdint>
#include <span>

#include "calib/time/civil_time.h"

namespace boresight {

// From 00:00:00 UTC of `utc_date` on, GPS - UTC = gps_minus_utc_s.
struct LeapSecondStep {
  CivilDate utc_date;
  int gps_minus_utc_s = 0;
};

// The steps in time order; the first is the GPS epoch (1980-01-06, 0 s), the last 2017-01-01 (18
// s).
std::span<const LeapSecondStep> LeapSecondSteps();

// GPS - UTC in seconds at the UTC time `t_utc_ns`. Throws std::out_of_range before the GPS epoch.
int GpsMinusUtcSeconds(std::int64_t t_utc_ns);

// GPS - UTC in seconds at the GPS time `t_gps_ns` (ns since the GPS epoch). During an inserted
// leap second (the GPS second that UTC labels 23:59:60) this is still the old value, so that
// second and the following one both map to 00:00:00 of the next UTC day (POSIX has no 23:59:60).
// Throws std::out_of_range for a negative `t_gps_ns`.
int GpsMinusUtcSecondsAtGpsTime(std::int64_t t_gps_ns);

}  // namespace boresight
