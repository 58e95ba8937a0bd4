// GPS time: week number and seconds of week, `t_gps_ns` (nanoseconds of GPS time since the GPS
// epoch 1980-01-06T00:00:00), and conversions to and from UTC `t_utc_ns` (nanoseconds since
// 1970-01-01T00:00:00 UTC, POSIX counting) through the leap-second table (leap_seconds.h):
//   t_utc_ns = t_gps_ns + kGpsEpochUtcNs - (GPS - UTC) * 1e9.
// Weeks are full week numbers counted from the epoch (not modulo 1024). Example: GPS week 2000,
// tow 0 s = 2018-05-06T00:00:00 GPS = 2018-05-05T23:59:42 UTC.
#pragma once

#include <cstdint>

#include "calib/time/civil_time.h"

namespace boresight {

inline constexpr std::int64_t kGpsSecondsPerWeek = 604'800;
// 1980-01-06T00:00:00 UTC as t_utc_ns (3657 days after 1970-01-01).
inline constexpr std::int64_t kGpsEpochUtcNs = 315'964'800 * kNsPerSecond;

struct GpsWeekTow {
  int week = 0;        // full GPS week number since the epoch
  double tow_s = 0.0;  // GPS seconds of week, [0, 604800)
};

// True when week >= 0 and tow_s is finite and in [0, 604800).
bool IsValidGpsWeekTow(int week, double tow_s);

// t_gps_ns of a week and time of week (tow rounded to the nearest ns). Throws
// std::invalid_argument when !IsValidGpsWeekTow(week, tow_s).
std::int64_t GpsNsFromWeekTow(int week, double tow_s);

// Week and time of week of t_gps_ns >= 0 (throws std::out_of_range for a negative time).
GpsWeekTow WeekTowFromGpsNs(std::int64_t t_gps_ns);

// GPS <-> UTC through the leap-second table (see GpsMinusUtcSecondsAtGpsTime for the inserted
// second itself). Both throw std::out_of_range before the GPS epoch.
std::int64_t UtcNsFromGpsNs(std::int64_t t_gps_ns);
std::int64_t GpsNsFromUtcNs(std::int64_t t_utc_ns);

// Shorthands through t_gps_ns.
std::int64_t UtcNsFromGpsWeekTow(int week, double tow_s);
GpsWeekTow GpsWeekTowFromUtcNs(std::int64_t t_utc_ns);

}  // namespace boresight
