#include "io/exif/camera_time.h"

#include <array>
#include <cstdio>
#include <stdexcept>

namespace boresight {
namespace {

std::string Quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

// The number written by text[begin, begin + count), which must be digits only.
bool Digits(std::string_view text, size_t begin, size_t count, int* value) {
  if (begin + count > text.size()) return false;
  int parsed = 0;
  for (size_t i = begin; i < begin + count; ++i) {
    if (!IsDigit(text[i])) return false;
    parsed = parsed * 10 + (text[i] - '0');
  }
  *value = parsed;
  return true;
}

// Floor division (towards minus infinity).
std::int64_t FloorDiv(std::int64_t a, std::int64_t b) { return a / b - ((a % b != 0) && (a < 0)); }

// Whole seconds from 1970-01-01 00:00:00 to `local` on the same clock, for any valid camera date
// (years 1..9999 overflow int64 nanoseconds but not seconds). Ignores local.nanosecond.
std::int64_t WholeSecondsSinceEpoch(const CivilDateTime& local) {
  const std::string problem = CivilDateTimeProblem(local);
  if (!problem.empty()) throw std::invalid_argument("camera time: " + problem);
  return DaysFromCivil({local.year, local.month, local.day}) * kSecondsPerDay + local.hour * 3600 +
         local.minute * 60 + local.second;
}

// Parses "YYYY?MM?DD?HH:MM:SS" with the given separators between date parts and before the time.
bool ParseCivil(std::string_view text, char date_separator, char time_separator,
                CivilDateTime* time) {
  if (text.size() != 19 || text[4] != date_separator || text[7] != date_separator ||
      text[10] != time_separator || text[13] != ':' || text[16] != ':') {
    return false;
  }
  CivilDateTime parsed;
  if (!Digits(text, 0, 4, &parsed.year) || !Digits(text, 5, 2, &parsed.month) ||
      !Digits(text, 8, 2, &parsed.day) || !Digits(text, 11, 2, &parsed.hour) ||
      !Digits(text, 14, 2, &parsed.minute) || !Digits(text, 17, 2, &parsed.second)) {
    return false;
  }
  *time = parsed;
  return true;
}

}  // namespace

std::string CivilDateTimeProblem(const CivilDateTime& time) {
  auto range = [](const char* what, int value, const char* limits) {
    return std::string(what) + " " + std::to_string(value) + " is not " + limits;
  };
  if (time.year < 1 || time.year > 9999) return range("year", time.year, "1..9999");
  if (time.month < 1 || time.month > 12) return range("month", time.month, "1..12");
  if (time.day < 1 || time.day > DaysInMonth(time.year, time.month)) {
    return "day " + std::to_string(time.day) + " is not a day of month " +
           std::to_string(time.month) + " of " + std::to_string(time.year);
  }
  if (time.hour < 0 || time.hour > 23) return range("hour", time.hour, "0..23");
  if (time.minute < 0 || time.minute > 59) return range("minute", time.minute, "0..59");
  if (time.second < 0 || time.second > 59) return range("second", time.second, "0..59");
  if (time.nanosecond < 0 || time.nanosecond >= kNsPerSecond) {
    return "nanosecond " + std::to_string(time.nanosecond) + " is not 0..999999999";
  }
  return "";
}

std::int64_t CameraTime::t_cam_ns() const { return NsFromCivil(local) + fraction_ns; }

double CameraTime::t_cam_s() const {
  return static_cast<double>(WholeSecondsSinceEpoch(local)) +
         static_cast<double>(local.nanosecond + fraction_ns) * 1e-9;
}

CameraTime CameraTime::FromTCamNs(std::int64_t t_cam_ns) {
  CameraTime time;
  time.local = CivilFromNs(t_cam_ns);
  time.fraction_ns = time.local.nanosecond;
  time.local.nanosecond = 0;
  return time;
}

bool ParseExifDateTime(std::string_view text, CivilDateTime* time, std::string* reason) {
  CivilDateTime parsed;
  if (!ParseCivil(text, ':', ' ', &parsed)) {
    *reason = Quoted(text) + " is not YYYY:MM:DD HH:MM:SS";
    return false;
  }
  const std::string problem = CivilDateTimeProblem(parsed);
  if (!problem.empty()) {
    *reason = Quoted(text) + " is not a valid date and time: " + problem;
    return false;
  }
  *time = parsed;
  return true;
}

bool ParseExifSubSeconds(std::string_view digits, std::int64_t* fraction_ns, std::string* reason) {
  if (digits.empty() || digits.size() > 9) {
    *reason = Quoted(digits) + " is not 1 to 9 digits of a fraction of a second";
    return false;
  }
  std::int64_t value = 0;
  for (char c : digits) {
    if (!IsDigit(c)) {
      *reason = Quoted(digits) + " is not 1 to 9 digits of a fraction of a second";
      return false;
    }
    value = value * 10 + (c - '0');
  }
  for (size_t i = digits.size(); i < 9; ++i) value *= 10;
  *fraction_ns = value;
  return true;
}

bool ParseExifUtcOffset(std::string_view text, int* offset_s, std::string* reason) {
  int hours = 0;
  int minutes = 0;
  if (text.size() != 6 || (text[0] != '+' && text[0] != '-') || text[3] != ':' ||
      !Digits(text, 1, 2, &hours) || !Digits(text, 4, 2, &minutes)) {
    *reason = Quoted(text) + " is not +HH:MM or -HH:MM";
    return false;
  }
  const int magnitude_s = hours * 3600 + minutes * 60;
  if (minutes > 59 || magnitude_s > 14 * 3600) {
    *reason = Quoted(text) + " is not an offset within -14:00..+14:00";
    return false;
  }
  *offset_s = text[0] == '-' ? -magnitude_s : magnitude_s;
  return true;
}

bool ParseIsoCameraTime(std::string_view text, CameraTime* time, std::string* reason) {
  const std::string shape = " is not YYYY-MM-DDTHH:MM:SS[.fraction of 1 to 9 digits]";
  CameraTime parsed;
  if (text.size() < 19 || !ParseCivil(text.substr(0, 19), '-', 'T', &parsed.local)) {
    *reason = Quoted(text) + shape;
    return false;
  }
  if (text.size() > 19) {
    std::string unused;
    if (text[19] != '.' || !ParseExifSubSeconds(text.substr(20), &parsed.fraction_ns, &unused)) {
      *reason = Quoted(text) + shape;
      return false;
    }
  }
  const std::string problem = CivilDateTimeProblem(parsed.local);
  if (!problem.empty()) {
    *reason = Quoted(text) + " is not a valid date and time: " + problem;
    return false;
  }
  *time = parsed;
  return true;
}

std::string FormatIsoCameraTime(const CameraTime& time, int fraction_digits) {
  if (fraction_digits < 0 || fraction_digits > 9) {
    throw std::invalid_argument("FormatIsoCameraTime: fraction_digits " +
                                std::to_string(fraction_digits) + " is not 0..9");
  }
  std::int64_t unit_ns = 1;
  for (int i = fraction_digits; i < 9; ++i) unit_ns *= 10;
  const std::int64_t t_ns = time.t_cam_ns();
  const std::int64_t rounded_units = FloorDiv(t_ns + unit_ns / 2, unit_ns);
  const CameraTime rounded = CameraTime::FromTCamNs(rounded_units * unit_ns);
  const std::string problem = CivilDateTimeProblem(rounded.local);
  if (!problem.empty()) {
    throw std::invalid_argument("FormatIsoCameraTime: not a writable time: " + problem);
  }
  const CivilDateTime& c = rounded.local;
  std::array<char, 40> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%04d-%02d-%02dT%02d:%02d:%02d", c.year, c.month,
                c.day, c.hour, c.minute, c.second);
  std::string text = buffer.data();
  if (fraction_digits > 0) {
    std::snprintf(buffer.data(), buffer.size(), ".%0*lld", fraction_digits,
                  static_cast<long long>(rounded.fraction_ns / unit_ns));
    text += buffer.data();
  }
  return text;
}

}  // namespace boresight
