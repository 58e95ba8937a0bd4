#include "io/nmea/nmea_attitude_sentences.h"

#include <cmath>
#include <string>

#include "calib/geometry/angles.h"
#include "io/nmea/nmea_fields.h"

namespace boresight {
namespace {

AngleStatus StatusField(const NmeaSentence& sentence, int field) {
  const char letter = LetterField(sentence, field);
  switch (letter) {
    case 0:
      return AngleStatus::kMissing;
    case 'L':
    case 'M':
    case 'N':
    case 'O':
    case 'P':
    case 'C':
      return static_cast<AngleStatus>(letter);
    default:
      throw NmeaFieldError(field, "status '" + std::string(1, letter) + "' is not L M N O P C");
  }
}

double HeadingField(const NmeaSentence& sentence, int field) {
  const double heading_deg = OptionalDouble(sentence, field);
  if (heading_deg < 0.0 || heading_deg > 360.0) {
    throw NmeaFieldError(
        field, "heading '" + std::string(sentence.Field(field)) + "' is outside [0, 360]");
  }
  return WrapTo2PiRad(RadFromDeg(heading_deg));
}

double AngleField(const NmeaSentence& sentence, int field, double limit_deg) {
  const double angle_deg = OptionalDouble(sentence, field);
  if (std::abs(angle_deg) > limit_deg) {
    throw NmeaFieldError(field, "angle '" + std::string(sentence.Field(field)) + "' is outside +-" +
                                    std::to_string(static_cast<int>(limit_deg)) + " deg");
  }
  return RadFromDeg(angle_deg);
}

double SigmaField(const NmeaSentence& sentence, int field) {
  const double sigma_deg = OptionalDouble(sentence, field);
  if (sigma_deg < 0.0) throw NmeaFieldError(field, "negative standard deviation");
  return RadFromDeg(sigma_deg);
}

void ExpectLetter(const NmeaSentence& sentence, int field, char expected) {
  const char letter = LetterField(sentence, field);
  if (letter != 0 && letter != expected) {
    throw NmeaFieldError(field,
                         "'" + std::string(1, letter) + "' is not " + std::string(1, expected));
  }
}

// East-positive angle from a value and an E/W field; NaN when the value is empty.
double EastPositiveField(const NmeaSentence& sentence, int field) {
  if (IsEmptyField(sentence, field)) return std::nan("");
  const double value_rad = RadFromDeg(RequiredDouble(sentence, field));
  const char letter = LetterField(sentence, field + 1);
  if (letter == 'E') return value_rad;
  if (letter == 'W') return -value_rad;
  throw NmeaFieldError(field + 1, "'" + std::string(sentence.Field(field + 1)) + "' is not E or W");
}

GeotaggerAttitude Start(const NmeaSentence& sentence, int line) {
  GeotaggerAttitude attitude;
  attitude.line = line;
  attitude.talker = sentence.talker;
  attitude.sentence = sentence.type;
  return attitude;
}

}  // namespace

bool IsAttitudePashr(const NmeaSentence& sentence) {
  const std::string_view text = sentence.Field(1);
  if (text.size() < 6) return false;
  for (char c : text) {
    if ((c < '0' || c > '9') && c != '.') return false;
  }
  return true;
}

GeotaggerAttitude DecodePtnthpr(const NmeaSentence& sentence, int line) {
  GeotaggerAttitude attitude = Start(sentence, line);
  attitude.heading_rad = HeadingField(sentence, 1);
  attitude.heading_status = StatusField(sentence, 2);
  attitude.pitch_rad = AngleField(sentence, 3, 90.0);
  attitude.pitch_status = StatusField(sentence, 4);
  attitude.roll_rad = AngleField(sentence, 5, 180.0);
  attitude.roll_status = StatusField(sentence, 6);
  return attitude;
}

GeotaggerAttitude DecodePashr(const NmeaSentence& sentence, int line) {
  GeotaggerAttitude attitude = Start(sentence, line);
  attitude.time.has_time_of_day = TimeOfDayField(sentence, 1, &attitude.time.time_of_day_s);
  // Without its own time the record falls back to the epoch rule like a time-less sentence.
  attitude.time_source = attitude.time.has_time_of_day ? TimeSource::kOwn : TimeSource::kNone;
  attitude.heading_rad = HeadingField(sentence, 2);
  ExpectLetter(sentence, 3, 'T');
  attitude.heading_is_true = LetterField(sentence, 3) == 'T';
  attitude.roll_rad = AngleField(sentence, 4, 180.0);
  attitude.pitch_rad = AngleField(sentence, 5, 90.0);
  attitude.heave_m = OptionalDouble(sentence, 6);
  attitude.roll_sigma_rad = SigmaField(sentence, 7);
  attitude.pitch_sigma_rad = SigmaField(sentence, 8);
  attitude.heading_sigma_rad = SigmaField(sentence, 9);
  attitude.aiding_status = OptionalInt(sentence, 10);
  attitude.imu_status = OptionalInt(sentence, 11);
  return attitude;
}

GeotaggerAttitude DecodeHdt(const NmeaSentence& sentence, int line) {
  GeotaggerAttitude attitude = Start(sentence, line);
  attitude.heading_rad = HeadingField(sentence, 1);
  ExpectLetter(sentence, 2, 'T');
  attitude.heading_is_true = true;
  return attitude;
}

GeotaggerAttitude DecodeHdm(const NmeaSentence& sentence, int line) {
  GeotaggerAttitude attitude = Start(sentence, line);
  attitude.heading_rad = HeadingField(sentence, 1);
  ExpectLetter(sentence, 2, 'M');
  return attitude;
}

GeotaggerAttitude DecodeHdg(const NmeaSentence& sentence, int line) {
  GeotaggerAttitude attitude = Start(sentence, line);
  attitude.heading_rad = HeadingField(sentence, 1);
  attitude.deviation_rad = EastPositiveField(sentence, 2);
  attitude.variation_rad = EastPositiveField(sentence, 4);
  return attitude;
}

}  // namespace boresight
