// Proleptic Gregorian calendar arithmetic without time zones: a civil date and time of day <->
// days and nanoseconds since 1970-01-01T00:00:00 of the same clock.
//
// The clock is the caller's: UTC (the count is then `t_utc_ns`, POSIX time: every day has
// 86400 s and leap seconds are not counted), GPS time, or a camera's local EXIF clock
// (`t_cam`). No time zone or daylight-saving rule is ever applied. Units: days, nanoseconds.
#pragma once

#include <cstdint>

namespace boresight {

inline constexpr std::int64_t kNsPerSecond = 1'000'000'000;
inline constexpr std::int64_t kSecondsPerDay = 86'400;

// A calendar date (proleptic Gregorian; month 1..12, day 1..31).
struct CivilDate {
  int year = 1970;
  int month = 1;
  int day = 1;

  bool operator==(const CivilDate&) const = default;
};

// A calendar date and time of day. second is 0..59: a leap second (23:59:60) has no POSIX count.
struct CivilDateTime {
  int year = 1970;
  int month = 1;
  int day = 1;
  int hour = 0;                 // 0..23
  int minute = 0;               // 0..59
  int second = 0;               // 0..59
  std::int64_t nanosecond = 0;  // 0..999'999'999

  bool operator==(const CivilDateTime&) const = default;
};

bool IsLeapYear(int year);

// 28..31. Throws std::invalid_argument for a month outside 1..12.
int DaysInMonth(int year, int month);

// Days since 1970-01-01 (negative before). Throws std::invalid_argument for an invalid date or a
// year outside [-1'000'000, 1'000'000].
std::int64_t DaysFromCivil(const CivilDate& date);

// The date `days` after 1970-01-01 (floor semantics for negative counts).
CivilDate CivilFromDays(std::int64_t days);

// Nanoseconds since 1970-01-01T00:00:00 of the same clock. Throws std::invalid_argument for an
// invalid field (naming it) or a time outside the int64 range (years 1678..2261).
std::int64_t NsFromCivil(const CivilDateTime& time);

// The civil date and time `t_ns` nanoseconds after 1970-01-01T00:00:00 (any int64).
CivilDateTime CivilFromNs(std::int64_t t_ns);

}  // namespace boresight
