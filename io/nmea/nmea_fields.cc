#include "io/nmea/nmea_fields.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "io/number_text.h"

namespace boresight {
namespace {

std::string Quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

bool AllDigits(std::string_view text) {
  if (text.empty()) return false;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

// Degrees from `d...dmm.mmmm` with `degree_digits` digits of degrees.
double DegreesMinutes(const NmeaSentence& sentence, int field, int degree_digits, double max_deg) {
  const std::string_view text = sentence.Field(field);
  const std::size_t dot = text.find('.');
  const std::string_view whole = text.substr(0, dot);
  if (whole.size() < 3 || whole.size() > static_cast<std::size_t>(degree_digits) + 2 ||
      !AllDigits(whole)) {
    throw NmeaFieldError(field, Quoted(text) + " is not " +
                                    std::string(static_cast<std::size_t>(degree_digits), 'd') +
                                    "mm.mmmm");
  }
  const std::size_t split = whole.size() - 2;
  std::string reason;
  double degrees = 0.0;
  double minutes = 0.0;
  if (!ParseFiniteDouble(text.substr(0, split), &degrees, &reason) ||
      !ParseFiniteDouble(text.substr(split), &minutes, &reason)) {
    throw NmeaFieldError(field, reason);
  }
  if (minutes >= 60.0) throw NmeaFieldError(field, Quoted(text) + " has minutes >= 60");
  const double value_deg = degrees + minutes / 60.0;
  if (value_deg > max_deg) throw NmeaFieldError(field, Quoted(text) + " is out of range");
  return value_deg;
}

double SignedAngle(const NmeaSentence& sentence, int field, int degree_digits, double max_deg,
                   char positive, char negative) {
  const bool value_empty = IsEmptyField(sentence, field);
  const bool letter_empty = IsEmptyField(sentence, field + 1);
  if (value_empty && letter_empty) return std::numeric_limits<double>::quiet_NaN();
  if (value_empty) throw NmeaFieldError(field, "empty, but its hemisphere is given");
  const char letter = LetterField(sentence, field + 1);
  if (letter != positive && letter != negative) {
    throw NmeaFieldError(field + 1, Quoted(sentence.Field(field + 1)) + " is not " +
                                        std::string(1, positive) + " or " +
                                        std::string(1, negative));
  }
  const double value_deg = DegreesMinutes(sentence, field, degree_digits, max_deg);
  return letter == positive ? value_deg : -value_deg;
}

}  // namespace

bool IsEmptyField(const NmeaSentence& sentence, int field) { return sentence.Field(field).empty(); }

double OptionalDouble(const NmeaSentence& sentence, int field) {
  if (IsEmptyField(sentence, field)) return std::numeric_limits<double>::quiet_NaN();
  return RequiredDouble(sentence, field);
}

double RequiredDouble(const NmeaSentence& sentence, int field) {
  double value = 0.0;
  std::string reason;
  if (!ParseFiniteDouble(sentence.Field(field), &value, &reason)) {
    throw NmeaFieldError(field, reason);
  }
  return value;
}

int OptionalInt(const NmeaSentence& sentence, int field) {
  if (IsEmptyField(sentence, field)) return -1;
  int value = 0;
  std::string reason;
  if (!ParseInt(sentence.Field(field), &value, &reason)) throw NmeaFieldError(field, reason);
  if (value < 0) throw NmeaFieldError(field, Quoted(sentence.Field(field)) + " is negative");
  return value;
}

bool TimeOfDayField(const NmeaSentence& sentence, int field, double* time_of_day_s) {
  const std::string_view text = sentence.Field(field);
  if (text.empty()) return false;
  const std::string_view whole = text.substr(0, text.find('.'));
  if (whole.size() != 6 || !AllDigits(whole)) {
    throw NmeaFieldError(field, Quoted(text) + " is not a time hhmmss.ss");
  }
  const int hours = (whole[0] - '0') * 10 + (whole[1] - '0');
  const int minutes = (whole[2] - '0') * 10 + (whole[3] - '0');
  double seconds = 0.0;
  std::string reason;
  if (!ParseFiniteDouble(text.substr(4), &seconds, &reason)) {
    throw NmeaFieldError(field, Quoted(text) + " is not a time hhmmss.ss");
  }
  if (hours > 23 || minutes > 59 || seconds >= 61.0) {
    throw NmeaFieldError(field, Quoted(text) + " is not a valid time of day");
  }
  *time_of_day_s = hours * 3600.0 + minutes * 60.0 + seconds;
  return true;
}

void CheckCivilDate(const CivilDate& date, int field) {
  const std::string text =
      std::to_string(date.year) + "-" + std::to_string(date.month) + "-" + std::to_string(date.day);
  if (date.month < 1 || date.month > 12 || date.day < 1 ||
      date.day > DaysInMonth(date.year, date.month)) {
    throw NmeaFieldError(field, "no such date " + text);
  }
  try {
    (void)NsFromCivil({date.year, date.month, date.day, 0, 0, 0, 0});
  } catch (const std::invalid_argument& error) {
    throw NmeaFieldError(field, "date " + text + " has no t_utc_ns (" + error.what() + ")");
  }
}

bool DdmmyyField(const NmeaSentence& sentence, int field, CivilDate* date) {
  const std::string_view text = sentence.Field(field);
  if (text.empty()) return false;
  if (text.size() != 6 || !AllDigits(text)) {
    throw NmeaFieldError(field, Quoted(text) + " is not a date ddmmyy");
  }
  CivilDate parsed;
  parsed.day = (text[0] - '0') * 10 + (text[1] - '0');
  parsed.month = (text[2] - '0') * 10 + (text[3] - '0');
  const int yy = (text[4] - '0') * 10 + (text[5] - '0');
  parsed.year = yy >= 80 ? 1900 + yy : 2000 + yy;
  CheckCivilDate(parsed, field);
  *date = parsed;
  return true;
}

double LatitudeField(const NmeaSentence& sentence, int field) {
  return SignedAngle(sentence, field, 2, 90.0, 'N', 'S');
}

double LongitudeField(const NmeaSentence& sentence, int field) {
  return SignedAngle(sentence, field, 3, 180.0, 'E', 'W');
}

char LetterField(const NmeaSentence& sentence, int field) {
  const std::string_view text = sentence.Field(field);
  if (text.empty()) return 0;
  if (text.size() != 1) throw NmeaFieldError(field, Quoted(text) + " is not a single letter");
  return text.front();
}

UtcStamp UtcStampFromDate(const CivilDate& date, double time_of_day_s) {
  UtcStamp stamp;
  stamp.has_time_of_day = true;
  stamp.time_of_day_s = time_of_day_s;
  stamp.has_date = true;
  stamp.t_utc_ns = DaysFromCivil(date) * kNsPerDay + std::llround(time_of_day_s * 1e9);
  return stamp;
}

}  // namespace boresight
