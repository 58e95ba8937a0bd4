// PhotoExif: what boresight takes from a photo's EXIF: the camera's identity, its capture time in
// the camera clock and, when the camera wrote one, its GPS fix. Read by read_photo_exif.h.
//
// Times: t_cam_* count from 1970-01-01 00:00:00 of the camera's own clock, taken at face value with
// no zone (camera_time.h). t_utc_* count from 1970-01-01 00:00:00 UTC (POSIX, no leap seconds).
// Angles: degrees for latitude and longitude (as GnssSample), radians for the image direction.
// Missing values are empty optionals (or "" for text, NaN for focal_length_mm); every tag that was
// present but unusable is named in `warnings`.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "io/exif/camera_time.h"

namespace boresight {

// The EXIF GPS IFD, decoded. Each member is set only when its tags are present and valid.
struct ExifGps {
  bool has_gps_ifd = false;       // the file has a readable GPS IFD (maybe without a fix)
  std::optional<double> lat_deg;  // GPSLatitude, north positive (sign from GPSLatitudeRef)
  std::optional<double> lon_deg;  // GPSLongitude, east positive (sign from GPSLongitudeRef)
  // GPSAltitude with the sign of GPSAltitudeRef (1 = below sea level gives a negative value):
  // height above mean sea level as the receiver reports it, not an ellipsoidal height.
  std::optional<double> altitude_msl_m;
  std::optional<std::string> date_stamp;        // GPSDateStamp as written, "YYYY:MM:DD" (UTC)
  std::optional<double> time_of_day_utc_s;      // GPSTimeStamp: seconds after UTC midnight
  std::optional<std::int64_t> t_utc_ns;         // GPSDateStamp + GPSTimeStamp, ns since 1970 UTC
  std::optional<double> t_utc_s;                // the same in seconds
  std::optional<double> img_direction_rad;      // GPSImgDirection, from north towards east
  std::string img_direction_ref;                // GPSImgDirectionRef: "T" true, "M" magnetic, ""
  std::optional<double> h_positioning_error_m;  // GPSHPositioningError (metres; not a DOP)
  std::string map_datum;                        // GPSMapDatum as written ("WGS-84"), "" if absent
};

struct PhotoExif {
  std::string file_name;      // the image's file name without folder ("DSCN0010.jpg")
  std::string make;           // Exif.Image.Make, trimmed; "" when absent
  std::string model;          // Exif.Image.Model
  std::string serial_number;  // body serial (EXIF BodySerialNumber or the maker note's)
  std::string lens;           // LensModel, else the maker note's lens description
  double focal_length_mm = std::numeric_limits<double>::quiet_NaN();  // FocalLength; NaN unknown

  std::optional<std::string> date_time_original_text;  // "YYYY:MM:DD HH:MM:SS" as written
  std::optional<CivilDateTime> date_time_original;     // the same, parsed
  std::optional<std::string> sub_sec_time_original;    // SubSecTimeOriginal digits as written
  std::optional<std::string> offset_time_original;     // OffsetTimeOriginal as written ("+02:00")
  std::optional<int> utc_offset_s;  // OffsetTimeOriginal parsed: local time minus UTC, seconds

  // Capture time in the camera clock: DateTimeOriginal + SubSecTimeOriginal (fraction 0 when the
  // sub-seconds are absent or unusable). No zone applied.
  std::optional<CameraTime> t_cam;
  std::optional<std::int64_t> t_cam_ns;  // t_cam->t_cam_ns()
  std::optional<double> t_cam_s;         // t_cam->t_cam_s()
  // Only with OffsetTimeOriginal: t_cam_s - utc_offset_s, the camera clock turned into UTC by the
  // zone the camera states. The camera clock's own error remains in it.
  std::optional<double> t_utc_from_offset_s;

  ExifGps gps;

  // Each names the file and the tag: "DSCN0010.jpg: Exif.GPSInfo.GPSDateStamp: ...".
  std::vector<std::string> warnings;
};

}  // namespace boresight
