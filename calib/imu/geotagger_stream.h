// Value types of a GNSS/attitude text stream such as the Solmeta Geotagger's NMEA log: position
// fixes (GGA, RMC), dilutions (GSA), attitude and heading records (PTNTHPR, PASHR, HDT, HDM, HDG)
// and photo (flash) events, each with the UTC time the stream gives it.
//
// Clock: `utc`. A record's time is a UtcStamp: the time of day always (when the stream has one),
// the calendar date only when a dated sentence (RMC, ZDA) lets it be found; then t_utc_ns counts
// nanoseconds since 1970-01-01T00:00:00 UTC without leap seconds (POSIX time).
// Angles in radians: heading (yaw) from north towards east in [0, 2 pi), pitch positive with the
// device's x axis (nose) up, roll positive with its right side down, as the device reports them
// (their signs are the device's and are verified in the calibration, not assumed here).
// Missing values are NaN (doubles) or -1 (counts, codes). Line numbers are 1-based.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace boresight {

// The UTC time of a record.
struct UtcStamp {
  bool has_time_of_day = false;  // false: no time (a time-less sentence with no epoch found)
  double time_of_day_s = 0.0;    // seconds since UTC midnight, [0, 86401)
  bool has_date = false;         // true when the date (and so t_utc_ns) is known
  std::int64_t t_utc_ns = 0;     // ns since 1970-01-01T00:00:00 UTC (POSIX), when has_date
};

// Where a record's time came from.
enum class TimeSource {
  kOwn,             // the sentence carries its own UTC time field (GGA, RMC, ZDA, PASHR)
  kPrecedingEpoch,  // time-less: the last epoch sentence before it (see geotagger docs)
  kFollowingEpoch,  // time-less: no epoch sentence before it, so the first one after it
  kNone,            // time-less and the stream has no epoch sentence at all
};

// One position/time sentence: GGA or RMC. Fields a sentence does not carry stay missing.
struct GeotaggerFix {
  int line = 0;          // line of the sentence in the stream
  std::string talker;    // "GP", "GN", "GL", ...
  std::string sentence;  // "GGA" or "RMC"
  UtcStamp time;         // own time field (GGA, RMC)
  bool valid = false;    // GGA: quality 1..6, satellites not 0; RMC: status 'A' (and mode not 'N')
  double lat_deg = std::numeric_limits<double>::quiet_NaN();  // WGS84, positive north
  double lon_deg = std::numeric_limits<double>::quiet_NaN();  // WGS84, positive east
  int gga_quality = -1;     // GGA field 6: 0 invalid, 1 GPS, 2 DGPS, 4 RTK fixed, 5 float, 6 est.
  int num_satellites = -1;  // GGA satellites in use
  double hdop = std::numeric_limits<double>::quiet_NaN();     // GGA horizontal dilution
  double h_msl_m = std::numeric_limits<double>::quiet_NaN();  // GGA altitude above the geoid
  double geoid_separation_m = std::numeric_limits<double>::quiet_NaN();  // ellipsoid - geoid
  double h_ellipsoid_m = std::numeric_limits<double>::quiet_NaN();       // h_msl_m + separation
  double dgps_age_s = std::numeric_limits<double>::quiet_NaN();          // GGA age of corrections
  double ground_speed_m_s = std::numeric_limits<double>::quiet_NaN();    // RMC, from knots
  double course_over_ground_rad = std::numeric_limits<double>::quiet_NaN();  // RMC, true
  double magnetic_variation_rad = std::numeric_limits<double>::quiet_NaN();  // RMC, east +
  char rmc_mode = 0;  // RMC FAA mode letter (A, D, E, N, ...), 0 when absent
};

// One GSA sentence: fix dimension and dilutions. It has no time field.
struct GeotaggerDop {
  int line = 0;
  std::string talker;
  UtcStamp time;  // from the epoch rule
  TimeSource time_source = TimeSource::kNone;
  int time_from_line = 0;          // line of the epoch sentence that gave the time, 0 if none
  int fix_dimension = -1;          // 1 no fix, 2 2-D, 3 3-D
  std::vector<int> satellite_ids;  // satellites used in the solution
  double pdop = std::numeric_limits<double>::quiet_NaN();
  double hdop = std::numeric_limits<double>::quiet_NaN();
  double vdop = std::numeric_limits<double>::quiet_NaN();
};

// Status letter of a PTNTHPR angle (True North / Honeywell compasses, Solmeta).
enum class AngleStatus : char {
  kMissing = 0,  // no status field
  kLowAlarm = 'L',
  kLowWarning = 'M',
  kNormal = 'N',
  kHighWarning = 'O',
  kHighAlarm = 'P',
  kTuningAnalog = 'C',  // tuning the analog circuit
};

// True for the statuses whose angle can be trusted (M, N, O), as ExifTool also accepts.
inline bool IsUsableAngleStatus(AngleStatus status) {
  return status == AngleStatus::kLowWarning || status == AngleStatus::kNormal ||
         status == AngleStatus::kHighWarning;
}

// One attitude or heading sentence.
struct GeotaggerAttitude {
  int line = 0;
  std::string talker;    // "P" + vendor for PTNTHPR/PASHR ("PTNT", "PASH"), else talker
  std::string sentence;  // "PTNTHPR", "PASHR", "HDT", "HDM" or "HDG"
  UtcStamp time;         // own (PASHR) or from the epoch rule (the others)
  TimeSource time_source = TimeSource::kNone;
  int time_from_line = 0;  // line of the epoch sentence that gave the time, 0 if own/none
  double heading_rad = std::numeric_limits<double>::quiet_NaN();  // [0, 2 pi)
  bool heading_is_true = false;  // true: from true north (HDT, PASHR 'T'); false: magnetic
  double pitch_rad = std::numeric_limits<double>::quiet_NaN();
  double roll_rad = std::numeric_limits<double>::quiet_NaN();
  AngleStatus heading_status = AngleStatus::kMissing;  // PTNTHPR only
  AngleStatus pitch_status = AngleStatus::kMissing;
  AngleStatus roll_status = AngleStatus::kMissing;
  double heave_m = std::numeric_limits<double>::quiet_NaN();         // PASHR
  double roll_sigma_rad = std::numeric_limits<double>::quiet_NaN();  // PASHR 1-sigma
  double pitch_sigma_rad = std::numeric_limits<double>::quiet_NaN();
  double heading_sigma_rad = std::numeric_limits<double>::quiet_NaN();
  int aiding_status = -1;  // PASHR field 10 (GNSS aiding quality)
  int imu_status = -1;     // PASHR field 11
  double deviation_rad = std::numeric_limits<double>::quiet_NaN();  // HDG, east positive
  double variation_rad = std::numeric_limits<double>::quiet_NaN();  // HDG, east positive
};

// One ZDA sentence: UTC time with the full date, and the local zone.
struct GeotaggerZda {
  int line = 0;
  std::string talker;
  UtcStamp time;               // own time and date
  int local_zone_minutes = 0;  // local time - UTC, minutes (0 when the fields are empty)
};

// A photo event: a Solmeta `flash` line. It has no time field.
struct GeotaggerFlash {
  int line = 0;
  UtcStamp time;  // from the epoch rule
  TimeSource time_source = TimeSource::kNone;
  int time_from_line = 0;
};

// Everything decoded from one stream, each vector in stream order.
struct GeotaggerStream {
  std::vector<GeotaggerFix> fixes;           // GGA and RMC
  std::vector<GeotaggerDop> dops;            // GSA
  std::vector<GeotaggerAttitude> attitudes;  // PTNTHPR, PASHR, HDT, HDM, HDG
  std::vector<GeotaggerFlash> flashes;       // flash lines
  std::vector<GeotaggerZda> zdas;            // ZDA
};

}  // namespace boresight
