// Decoders for the field kinds of NMEA 0183 sentences: UTC time of day `hhmmss.ss`, dates
// `ddmmyy` and day/month/year, latitude `ddmm.mmmm` + N/S, longitude `dddmm.mmmm` + E/W, and
// optional numbers (an empty field means "no data" and gives NaN or -1).
//
// Every decoder throws NmeaFieldError naming the 1-based field number and what is wrong; the
// reader turns it into a reported, rejected sentence. Units are in the names; angles in degrees
// here, as the sentences write them (the sentence decoders convert to radians).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "calib/imu/geotagger_stream.h"
#include "calib/time/civil_time.h"
#include "io/nmea/nmea_sentence.h"

namespace boresight {

// A field that cannot be decoded: `field` is its 1-based number in the sentence.
class NmeaFieldError : public std::runtime_error {
 public:
  NmeaFieldError(int field, const std::string& reason)
      : std::runtime_error("field " + std::to_string(field) + ": " + reason), field_(field) {}
  [[nodiscard]] int field() const { return field_; }

 private:
  int field_;
};

// Dates are calib's CivilDate (calib/time/civil_time.h), counted with DaysFromCivil and
// CivilFromDays.
inline constexpr std::int64_t kNsPerDay = kSecondsPerDay * kNsPerSecond;

// The stamp of `time_of_day_s` (seconds since midnight) on `date` (a date CheckCivilDate accepts).
UtcStamp UtcStampFromDate(const CivilDate& date, double time_of_day_s);

// True when `field` of the sentence is empty (no data).
bool IsEmptyField(const NmeaSentence& sentence, int field);

// Optional number: NaN when empty, throws when present but not a finite number.
double OptionalDouble(const NmeaSentence& sentence, int field);
// Required number: throws when empty or not a number.
double RequiredDouble(const NmeaSentence& sentence, int field);
// Optional non-negative integer: -1 when empty.
int OptionalInt(const NmeaSentence& sentence, int field);

// UTC time of day `hhmmss[.s...]` in seconds since midnight; hh < 24, mm < 60, ss < 61.
// Returns false when the field is empty.
bool TimeOfDayField(const NmeaSentence& sentence, int field, double* time_of_day_s);

// Date `ddmmyy`; two-digit years 80..99 are 19yy, 00..79 are 20yy (GPS began in 1980).
// Returns false when the field is empty.
bool DdmmyyField(const NmeaSentence& sentence, int field, CivilDate* date);

// Checks a date read from separate fields (ZDA) and throws naming `field` when it is invalid or
// its day cannot be counted as t_utc_ns (int64 nanoseconds since 1970: years 1678..2261).
void CheckCivilDate(const CivilDate& date, int field);

// Latitude from `ddmm.mmmm` in `field` and N/S in `field + 1`, in degrees positive north;
// longitude from `dddmm.mmmm` and E/W, positive east. NaN when both fields are empty; throws
// when only one is present or a value is out of range.
double LatitudeField(const NmeaSentence& sentence, int field);
double LongitudeField(const NmeaSentence& sentence, int field);

// A single letter field (status, unit, mode); 0 when empty; throws when longer than one char.
char LetterField(const NmeaSentence& sentence, int field);

}  // namespace boresight
