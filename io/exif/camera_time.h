// Clock readings as calendars show them, and the project's representation of a camera's capture
// time (the `cam` clock of docs/conventions.md).
//
// A camera writes its clock as local civil time with no zone: EXIF DateTimeOriginal
// "YYYY:MM:DD HH:MM:SS" plus SubSecTimeOriginal (fraction digits), and images.csv carries the same
// reading as "YYYY-MM-DDTHH:MM:SS.ffffff". Both become a CameraTime, whose t_cam_ns / t_cam_s count
// the nanoseconds / seconds from 1970-01-01 00:00:00 *of the camera's clock*: the reading is taken
// at face value, every day has 86400 s, no time zone and no leap second is applied. The offset and
// drift of that clock against UTC are unknown here; calib/time estimates them.
// Dates are proleptic Gregorian, years 1 to 9999; the calendar arithmetic is
// calib/time/civil_time.h (CivilDateTime, DaysFromCivil, NsFromCivil, CivilFromNs).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "calib/time/civil_time.h"

namespace boresight {

// Why the fields are not a valid camera date and time ("month 13 is not 1..12", "day 29 is not a
// day of month 2 of 2023"); empty when they are valid. Checks the years 1..9999 that EXIF and
// images.csv can write, and every other field of CivilDateTime (second 0..59: camera clocks have
// no leap second; nanosecond 0..999'999'999).
std::string CivilDateTimeProblem(const CivilDateTime& time);

// One reading of the camera's clock: whole seconds as a civil time plus a fraction.
struct CameraTime {
  CivilDateTime local;           // the whole seconds of the reading, no zone; local.nanosecond = 0
  std::int64_t fraction_ns = 0;  // 0..999'999'999, from SubSecTimeOriginal or the ISO fraction

  // Nanoseconds from 1970-01-01 00:00:00 of the camera clock (exact; local.nanosecond is added
  // too). Throws std::invalid_argument for an invalid field or a year outside 1678..2261 (int64).
  [[nodiscard]] std::int64_t t_cam_ns() const;
  // The same in seconds (a double resolves about 0.25 us at today's dates); any valid year.
  [[nodiscard]] double t_cam_s() const;
  // The reading whose t_cam_ns() is `t_cam_ns` (local.nanosecond = 0).
  static CameraTime FromTCamNs(std::int64_t t_cam_ns);
  bool operator==(const CameraTime&) const = default;
};

// Parses EXIF's "YYYY:MM:DD HH:MM:SS" (exactly that shape, 19 characters). On failure returns false
// with *reason, e.g. "'2016:9:28 18:18:05' is not YYYY:MM:DD HH:MM:SS", "'0000:00:00 00:00:00'
// is not a valid date: year 0 is not 1..9999".
bool ParseExifDateTime(std::string_view text, CivilDateTime* time, std::string* reason);

// Parses EXIF SubSecTime digits into nanoseconds: the digits are the decimal fraction of the
// second ("5" = 0.5 s, "813" = 0.813 s, "00" = 0). 1 to 9 digits, nothing else.
bool ParseExifSubSeconds(std::string_view digits, std::int64_t* fraction_ns, std::string* reason);

// Parses EXIF OffsetTime "+HH:MM" / "-HH:MM" (local time minus UTC) into seconds east of UTC;
// the offset must lie within -14:00..+14:00 and the minutes within 0..59.
bool ParseExifUtcOffset(std::string_view text, int* offset_s, std::string* reason);

// Parses images.csv's "YYYY-MM-DDTHH:MM:SS" with an optional '.' and 1 to 9 fraction digits.
bool ParseIsoCameraTime(std::string_view text, CameraTime* time, std::string* reason);

// "YYYY-MM-DDTHH:MM:SS.ffffff" with `fraction_digits` digits (0..9; 0 leaves out the '.'), the time
// rounded to the nearest unit of the last digit. Throws std::invalid_argument for a bad digit count
// or a time that t_cam_ns() cannot count (an invalid field, a year outside 1678..2261).
std::string FormatIsoCameraTime(const CameraTime& time, int fraction_digits = 6);

}  // namespace boresight
