// GPS week and seconds of week from the UTC time PX4 logs with a GNSS fix (time_utc_usec:
// microseconds since 1970-01-01 00:00:00 UTC), with the GPS - UTC leap seconds.
//
// Clocks: utc (microseconds since the Unix epoch, leap seconds not counted, as POSIX time);
// gps (week and seconds of week since 1980-01-06 00:00:00 UTC, continuous). gps = utc + leap
// seconds (18 s since 2017-01-01).
#pragma once

#include <cstdint>

namespace boresight::ulog {

// GPS - UTC in whole seconds at the given UTC time (seconds since the Unix epoch); 0 before
// 1981-07-01. The table ends with the leap second of 2017-01-01 (18 s).
int GpsMinusUtcLeapSeconds(std::int64_t unix_utc_s);

// Converts a UTC time in microseconds since the Unix epoch to GPS week and seconds of week.
// Returns false (outputs untouched) for a time before the GPS epoch (0 means "no time" in PX4).
bool GpsTimeFromUnixUtcUs(std::int64_t unix_utc_us, int* gps_week, double* gps_tow_s);

}  // namespace boresight::ulog
