#include "io/exif/exif_gps.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "calib/time/civil_time.h"
#include "io/number_text.h"

namespace boresight::exif_internal {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Degrees from the three rationals degrees, minutes, seconds; nullopt (warned) when a part is out
// of range (minutes and seconds 0..<60, the angle within `max_deg`).
std::optional<double> Angle(const ExifTags& tags, const char* key, double max_deg) {
  const std::optional<std::vector<double>> dms = tags.Rationals(key, 3);
  if (!dms) return std::nullopt;
  const double deg = (*dms)[0] + (*dms)[1] / 60.0 + (*dms)[2] / 3600.0;
  if ((*dms)[1] >= 60.0 || (*dms)[2] >= 60.0 || deg > max_deg) {
    tags.Warn(key, FormatDouble((*dms)[0]) + " deg " + FormatDouble((*dms)[1]) + " min " +
                       FormatDouble((*dms)[2]) + " s is not an angle of 0.." +
                       FormatDouble(max_deg) + " deg; ignored");
    return std::nullopt;
  }
  return deg;
}

// The sign the Ref letter gives (+1 for `positive`, -1 for `negative`), or 0 (warned).
int RefSign(const ExifTags& tags, const char* key, char positive, char negative) {
  const std::optional<std::string> ref = tags.Text(key);
  if (!ref) {
    tags.Warn(key, std::string("missing, so the hemisphere is unknown; position ignored"));
    return 0;
  }
  if (*ref == std::string(1, positive)) return 1;
  if (*ref == std::string(1, negative)) return -1;
  tags.Warn(key,
            "'" + *ref + "' is neither " + positive + " nor " + negative + "; position ignored");
  return 0;
}

void DecodePosition(const ExifTags& tags, ExifGps* gps) {
  const bool has_lat = tags.Find("Exif.GPSInfo.GPSLatitude") != nullptr;
  const bool has_lon = tags.Find("Exif.GPSInfo.GPSLongitude") != nullptr;
  if (!has_lat && !has_lon) return;
  if (has_lat != has_lon) {
    tags.Warn(has_lat ? "Exif.GPSInfo.GPSLongitude" : "Exif.GPSInfo.GPSLatitude",
              "missing while the other coordinate is given; position ignored");
    return;
  }
  const std::optional<double> lat = Angle(tags, "Exif.GPSInfo.GPSLatitude", 90.0);
  const std::optional<double> lon = Angle(tags, "Exif.GPSInfo.GPSLongitude", 180.0);
  const int lat_sign = RefSign(tags, "Exif.GPSInfo.GPSLatitudeRef", 'N', 'S');
  const int lon_sign = RefSign(tags, "Exif.GPSInfo.GPSLongitudeRef", 'E', 'W');
  if (!lat || !lon || lat_sign == 0 || lon_sign == 0) return;
  gps->lat_deg = lat_sign * *lat;
  gps->lon_deg = lon_sign * *lon;
}

void DecodeAltitude(const ExifTags& tags, ExifGps* gps) {
  const std::optional<std::vector<double>> altitude = tags.Rationals("Exif.GPSInfo.GPSAltitude", 1);
  if (!altitude) return;
  const char* ref_key = "Exif.GPSInfo.GPSAltitudeRef";
  long ref = 0;
  if (tags.Find(ref_key) == nullptr) {
    tags.Warn(ref_key, "missing; taken as 0 (above sea level), the EXIF default");
  } else {
    const std::optional<long> value = tags.Integer(ref_key);
    if (!value) return;
    if (*value != 0 && *value != 1) {
      tags.Warn(ref_key, std::to_string(*value) +
                             " is neither 0 (above) nor 1 (below sea level); altitude ignored");
      return;
    }
    ref = *value;
  }
  gps->altitude_msl_m = ref == 1 ? -(*altitude)[0] : (*altitude)[0];
}

void DecodeTime(const ExifTags& tags, ExifGps* gps) {
  const char* time_key = "Exif.GPSInfo.GPSTimeStamp";
  if (const std::optional<std::vector<double>> hms = tags.Rationals(time_key, 3)) {
    const double h = (*hms)[0];
    const double m = (*hms)[1];
    const double s = (*hms)[2];
    if (h < 0.0 || h >= 24.0 || h != std::floor(h) || m < 0.0 || m >= 60.0 || m != std::floor(m) ||
        s < 0.0 || s >= 61.0) {
      tags.Warn(time_key, FormatDouble(h) + " h " + FormatDouble(m) + " min " + FormatDouble(s) +
                              " s is not a time of day; ignored");
    } else {
      gps->time_of_day_utc_s = h * 3600.0 + m * 60.0 + s;
    }
  }
  const char* date_key = "Exif.GPSInfo.GPSDateStamp";
  if (const std::optional<std::string> date = tags.Text(date_key)) {
    CivilDateTime day;
    std::string reason;
    if (!ParseExifDateTime(*date + " 00:00:00", &day, &reason)) {
      tags.Warn(date_key, "'" + *date + "' is not a valid YYYY:MM:DD date; ignored");
    } else {
      gps->date_stamp = *date;
      if (gps->time_of_day_utc_s) {
        std::int64_t day_ns = 0;
        try {
          day_ns = NsFromCivil(day);
        } catch (const std::invalid_argument& error) {
          tags.Warn(date_key, "'" + *date + "' is outside the years of t_utc_ns (" + error.what() +
                                  "); no UTC time");
          return;
        }
        gps->t_utc_ns = day_ns + std::llround(*gps->time_of_day_utc_s * 1e9);
        const std::int64_t day_s = day_ns / kNsPerSecond;  // exact: midnight
        gps->t_utc_s = static_cast<double>(day_s) + *gps->time_of_day_utc_s;
      }
    }
  }
}

void DecodeDirection(const ExifTags& tags, ExifGps* gps) {
  const char* key = "Exif.GPSInfo.GPSImgDirection";
  const char* ref_key = "Exif.GPSInfo.GPSImgDirectionRef";
  const std::optional<std::string> ref = tags.Text(ref_key);
  gps->img_direction_ref = ref.value_or("");
  const std::optional<std::vector<double>> direction = tags.Rationals(key, 1);
  if (!direction) return;
  if ((*direction)[0] < 0.0 || (*direction)[0] > 360.0) {
    tags.Warn(key, FormatDouble((*direction)[0]) + " deg is not 0..360; ignored");
    return;
  }
  gps->img_direction_rad = (*direction)[0] * kDegToRad;
  if (gps->img_direction_ref != "T" && gps->img_direction_ref != "M") {
    tags.Warn(ref_key, "'" + gps->img_direction_ref +
                           "' is neither T (true) nor M (magnetic north): the reference of "
                           "GPSImgDirection is unknown");
  }
}

}  // namespace

ExifGps DecodeExifGps(const ExifTags& tags) {
  ExifGps gps;
  const Exiv2::Exifdatum* pointer = tags.Find("Exif.Image.GPSTag");
  gps.has_gps_ifd = tags.HasKeyWithPrefix("Exif.GPSInfo.");
  if (pointer != nullptr && !gps.has_gps_ifd) {
    tags.Warn("Exif.Image.GPSTag", "the file points to a GPS IFD that could not be read (" +
                                       std::to_string(pointer->count()) +
                                       " value(s)); no GPS data");
  }
  if (!gps.has_gps_ifd) return gps;
  DecodePosition(tags, &gps);
  DecodeAltitude(tags, &gps);
  DecodeTime(tags, &gps);
  DecodeDirection(tags, &gps);
  if (const std::optional<std::vector<double>> error =
          tags.Rationals("Exif.GPSInfo.GPSHPositioningError", 1)) {
    if ((*error)[0] < 0.0) {
      tags.Warn("Exif.GPSInfo.GPSHPositioningError", "negative; ignored");
    } else {
      gps.h_positioning_error_m = (*error)[0];
    }
  }
  gps.map_datum = tags.Text("Exif.GPSInfo.GPSMapDatum").value_or("");
  return gps;
}

}  // namespace boresight::exif_internal
