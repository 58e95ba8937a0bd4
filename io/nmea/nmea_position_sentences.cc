#include "io/nmea/nmea_position_sentences.h"

#include <cmath>
#include <string>

#include "calib/geometry/angles.h"
#include "calib/time/civil_time.h"
#include "io/nmea/nmea_fields.h"

namespace boresight {
namespace {

constexpr double kMetresPerSecondPerKnot = 1852.0 / 3600.0;

// Checks that a unit field is empty or holds `unit`.
void ExpectUnit(const NmeaSentence& sentence, int field, char unit) {
  const char letter = LetterField(sentence, field);
  if (letter != 0 && letter != unit) {
    throw NmeaFieldError(field,
                         "unit '" + std::string(1, letter) + "' is not " + std::string(1, unit));
  }
}

// +1 for east, -1 for west, throws for anything else.
double EastSign(const NmeaSentence& sentence, int field) {
  const char letter = LetterField(sentence, field);
  if (letter == 'E') return 1.0;
  if (letter == 'W') return -1.0;
  throw NmeaFieldError(field, "'" + std::string(sentence.Field(field)) + "' is not E or W");
}

}  // namespace

GeotaggerFix DecodeGga(const NmeaSentence& sentence, int line) {
  GeotaggerFix fix;
  fix.line = line;
  fix.talker = sentence.talker;
  fix.sentence = "GGA";
  fix.time.has_time_of_day = TimeOfDayField(sentence, 1, &fix.time.time_of_day_s);
  fix.lat_deg = LatitudeField(sentence, 2);
  fix.lon_deg = LongitudeField(sentence, 4);
  fix.gga_quality = OptionalInt(sentence, 6);
  // 7 manual input and 8 simulation are no measured fixes. 6 (estimated) stays valid: the
  // Solmeta GMAX example log writes 6 in every GGA while its RMC reports a differential fix.
  fix.num_satellites = OptionalInt(sentence, 7);
  // An explicit 0 satellites in use is no fix whatever the quality says (Hemisphere receivers
  // keep quality 1 and a held position while they have no satellite).
  fix.valid = fix.gga_quality >= 1 && fix.gga_quality <= 6 && fix.num_satellites != 0 &&
              !std::isnan(fix.lat_deg) && !std::isnan(fix.lon_deg);
  fix.hdop = OptionalDouble(sentence, 8);
  fix.h_msl_m = OptionalDouble(sentence, 9);
  ExpectUnit(sentence, 10, 'M');
  fix.geoid_separation_m = OptionalDouble(sentence, 11);
  ExpectUnit(sentence, 12, 'M');
  fix.h_ellipsoid_m = fix.h_msl_m + fix.geoid_separation_m;  // NaN when either is missing
  fix.dgps_age_s = OptionalDouble(sentence, 13);
  return fix;
}

GeotaggerFix DecodeRmc(const NmeaSentence& sentence, int line) {
  GeotaggerFix fix;
  fix.line = line;
  fix.talker = sentence.talker;
  fix.sentence = "RMC";
  double time_of_day_s = 0.0;
  const bool has_time = TimeOfDayField(sentence, 1, &time_of_day_s);
  const char status = LetterField(sentence, 2);
  if (status != 0 && status != 'A' && status != 'V') {
    throw NmeaFieldError(2, "status '" + std::string(sentence.Field(2)) + "' is not A or V");
  }
  fix.lat_deg = LatitudeField(sentence, 3);
  fix.lon_deg = LongitudeField(sentence, 5);
  const double speed_knots = OptionalDouble(sentence, 7);
  if (speed_knots < 0.0) throw NmeaFieldError(7, "negative speed");
  fix.ground_speed_m_s = speed_knots * kMetresPerSecondPerKnot;
  fix.course_over_ground_rad = WrapTo2PiRad(RadFromDeg(OptionalDouble(sentence, 8)));
  CivilDate date;
  const bool has_date = DdmmyyField(sentence, 9, &date);
  if (!IsEmptyField(sentence, 10)) {
    fix.magnetic_variation_rad = EastSign(sentence, 11) * RadFromDeg(RequiredDouble(sentence, 10));
  }
  fix.rmc_mode = LetterField(sentence, 12);
  fix.valid =
      status == 'A' && fix.rmc_mode != 'N' && !std::isnan(fix.lat_deg) && !std::isnan(fix.lon_deg);
  if (has_time && has_date) {
    fix.time = UtcStampFromDate(date, time_of_day_s);
  } else if (has_time) {
    fix.time.has_time_of_day = true;
    fix.time.time_of_day_s = time_of_day_s;
  }
  return fix;
}

GeotaggerZda DecodeZda(const NmeaSentence& sentence, int line) {
  GeotaggerZda zda;
  zda.line = line;
  zda.talker = sentence.talker;
  double time_of_day_s = 0.0;
  const bool has_time = TimeOfDayField(sentence, 1, &time_of_day_s);
  const int day = OptionalInt(sentence, 2);
  const int month = OptionalInt(sentence, 3);
  const int year = OptionalInt(sentence, 4);
  if (day >= 0 && month >= 0 && year >= 0) {
    if (sentence.Field(4).size() != 4) throw NmeaFieldError(4, "year is not 4 digits");
    const CivilDate date{year, month, day};
    CheckCivilDate(date, 2);
    if (has_time) zda.time = UtcStampFromDate(date, time_of_day_s);
  } else if (day >= 0 || month >= 0 || year >= 0) {
    throw NmeaFieldError(2, "day, month and year must be given together");
  } else if (has_time) {
    zda.time.has_time_of_day = true;
    zda.time.time_of_day_s = time_of_day_s;
  }
  if (!IsEmptyField(sentence, 5)) {
    const double zone_hours = RequiredDouble(sentence, 5);
    if (std::abs(zone_hours) > 13.0 || zone_hours != std::trunc(zone_hours)) {
      throw NmeaFieldError(5, "zone hours '" + std::string(sentence.Field(5)) + "' out of range");
    }
    const int zone_minutes = IsEmptyField(sentence, 6) ? 0 : OptionalInt(sentence, 6);
    if (zone_minutes > 59) throw NmeaFieldError(6, "zone minutes out of range");
    const bool negative = std::signbit(zone_hours) || sentence.Field(5).front() == '-';
    zda.local_zone_minutes =
        static_cast<int>(zone_hours) * 60 + (negative ? -zone_minutes : zone_minutes);
  }
  return zda;
}

GeotaggerDop DecodeGsa(const NmeaSentence& sentence, int line) {
  GeotaggerDop dop;
  dop.line = line;
  dop.talker = sentence.talker;
  const char selection = LetterField(sentence, 1);
  if (selection != 0 && selection != 'A' && selection != 'M') {
    throw NmeaFieldError(1, "selection mode is not A or M");
  }
  dop.fix_dimension = OptionalInt(sentence, 2);
  if (dop.fix_dimension == 0 || dop.fix_dimension > 3) {
    throw NmeaFieldError(2, "fix dimension '" + std::string(sentence.Field(2)) + "' not 1..3");
  }
  for (int field = 3; field <= 14; ++field) {
    const int id = OptionalInt(sentence, field);
    if (id >= 0) dop.satellite_ids.push_back(id);
  }
  dop.pdop = OptionalDouble(sentence, 15);
  dop.hdop = OptionalDouble(sentence, 16);
  dop.vdop = OptionalDouble(sentence, 17);
  return dop;
}

}  // namespace boresight
