#include "io/nmea/geotagger_sensor_log.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <string>

#include "calib/time/gps_time.h"

namespace boresight {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double LogSeconds(const UtcStamp& stamp) { return static_cast<double>(stamp.t_utc_ns) * 1e-9; }

int FixTypeFromGgaQuality(int quality) {
  switch (quality) {
    case 2:
      return 4;
    case 4:
      return 6;
    case 5:
      return 5;
    case 6:
      return 2;  // estimated: kept, but ranked below a measured fix
    default:
      return 3;  // 1 GPS, 3 PPS: a measured fix, taken as 3-D since GGA gives a height
  }
}

// The UTC time is converted to GPS week and time of week through the leap-second table; a time
// before the GPS epoch (1980-01-06) has none (gps_week = -1) and is counted in *pre_gps_epoch.
GnssSample EmptySample(const UtcStamp& stamp, int* pre_gps_epoch) {
  GnssSample sample;
  sample.t_log_s = LogSeconds(stamp);
  sample.gps_week = -1;
  if (stamp.t_utc_ns >= kGpsEpochUtcNs) {
    const GpsWeekTow gps = GpsWeekTowFromUtcNs(stamp.t_utc_ns);
    sample.gps_week = gps.week;
    sample.gps_tow_s = gps.tow_s;
  } else {
    ++*pre_gps_epoch;
  }
  sample.fix_type = 2;
  sample.num_satellites = 0;
  sample.hdop = kNaN;
  sample.lat_deg = kNaN;
  sample.lon_deg = kNaN;
  sample.h_msl_m = kNaN;
  sample.h_ellipsoid_m = kNaN;
  sample.h_sigma_m = kNaN;
  sample.v_sigma_m = kNaN;
  sample.velocity_in_ned_m_s = Eigen::Vector3d::Constant(kNaN);
  sample.ground_speed_m_s = kNaN;
  sample.course_over_ground_rad = kNaN;
  return sample;
}

bool IsFullAttitude(const GeotaggerAttitude& attitude) {
  if (std::isnan(attitude.heading_rad) || std::isnan(attitude.pitch_rad) ||
      std::isnan(attitude.roll_rad)) {
    return false;
  }
  if (attitude.sentence == "PASHR") return true;
  return attitude.sentence == "PTNTHPR" && IsUsableAngleStatus(attitude.heading_status) &&
         IsUsableAngleStatus(attitude.pitch_status) && IsUsableAngleStatus(attitude.roll_status);
}

}  // namespace

SensorLog SensorLogFromGeotaggerStream(const GeotaggerStream& stream, const ReadReport& report) {
  SensorLog log;
  log.report = report;
  int invalid_fixes = 0;
  int undated = 0;
  int pre_gps_epoch = 0;
  std::map<std::int64_t, std::size_t> sample_by_ms;
  for (const GeotaggerFix& fix : stream.fixes) {
    if (!fix.valid) {
      ++invalid_fixes;
      continue;
    }
    if (!fix.time.has_date) {
      ++undated;
      continue;
    }
    const std::int64_t key_ms = (fix.time.t_utc_ns + 500'000) / 1'000'000;
    auto [entry, inserted] = sample_by_ms.try_emplace(key_ms, log.gnss.size());
    if (inserted) log.gnss.push_back(EmptySample(fix.time, &pre_gps_epoch));
    GnssSample& sample = log.gnss[entry->second];
    if (fix.sentence == "GGA") {
      sample.fix_type = FixTypeFromGgaQuality(fix.gga_quality);
      sample.num_satellites = std::max(fix.num_satellites, 0);
      sample.hdop = fix.hdop;
      sample.lat_deg = fix.lat_deg;
      sample.lon_deg = fix.lon_deg;
      sample.h_msl_m = fix.h_msl_m;
      sample.h_ellipsoid_m = fix.h_ellipsoid_m;
    } else {
      if (std::isnan(sample.lat_deg)) {
        sample.lat_deg = fix.lat_deg;
        sample.lon_deg = fix.lon_deg;
      }
      sample.ground_speed_m_s = fix.ground_speed_m_s;
      sample.course_over_ground_rad = fix.course_over_ground_rad;
      sample.velocity_in_ned_m_s =
          Eigen::Vector3d(fix.ground_speed_m_s * std::cos(fix.course_over_ground_rad),
                          fix.ground_speed_m_s * std::sin(fix.course_over_ground_rad), kNaN);
    }
  }
  int partial_attitudes = 0;
  for (const GeotaggerAttitude& attitude : stream.attitudes) {
    if (!IsFullAttitude(attitude)) {
      ++partial_attitudes;
      continue;
    }
    if (!attitude.time.has_date) {
      ++undated;
      continue;
    }
    OnboardAttitudeSample sample;
    sample.t_log_s = LogSeconds(attitude.time);
    sample.ned_from_imu = {attitude.heading_rad, attitude.pitch_rad, attitude.roll_rad};
    log.onboard_attitude.push_back(sample);
  }
  int sequence = 0;
  for (const GeotaggerFlash& flash : stream.flashes) {
    ++sequence;
    if (!flash.time.has_date) {
      ++undated;
      continue;
    }
    TriggerEvent event;
    event.t_log_s = LogSeconds(flash.time);
    event.source = "flash";
    event.sequence = sequence;
    log.triggers.push_back(event);
  }
  const std::string& source = report.source;
  if (invalid_fixes > 0) {
    log.report.warnings.push_back(source + ": " + std::to_string(invalid_fixes) +
                                  " GGA/RMC fixes without a valid position left out of gnss");
  }
  if (partial_attitudes > 0) {
    log.report.warnings.push_back(
        source + ": " + std::to_string(partial_attitudes) +
        " heading-only or flagged attitude records left out of onboard_attitude");
  }
  if (undated > 0) {
    log.report.warnings.push_back(source + ": " + std::to_string(undated) +
                                  " records without a UTC date left out (no log clock)");
  }
  if (pre_gps_epoch > 0) {
    log.report.warnings.push_back(source + ": " + std::to_string(pre_gps_epoch) +
                                  " gnss samples dated before the GPS epoch 1980-01-06 have no "
                                  "GPS time (gps_week = -1)");
  }
  return log;
}

}  // namespace boresight
