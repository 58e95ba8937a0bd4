#include "io/ulog/ulog_gps_time.h"

#include "calib/time/gps_time.h"
#include "calib/time/leap_seconds.h"

namespace boresight::ulog {
namespace {

constexpr std::int64_t kGpsEpochUnixS = 315964800;  // 1980-01-06 00:00:00 UTC
constexpr std::int64_t kNsPerS = 1000000000;

}  // namespace

int GpsMinusUtcLeapSeconds(std::int64_t unix_utc_s) {
  // The project's one leap-second table (calib/time/leap_seconds.h).
  return unix_utc_s < kGpsEpochUnixS ? 0 : GpsMinusUtcSeconds(unix_utc_s * kNsPerS);
}

bool GpsTimeFromUnixUtcUs(std::int64_t unix_utc_us, int* gps_week, double* gps_tow_s) {
  if (unix_utc_us <= 0 || unix_utc_us / 1000000 < kGpsEpochUnixS) return false;
  const GpsWeekTow gps = GpsWeekTowFromUtcNs(unix_utc_us * 1000);
  *gps_week = gps.week;
  *gps_tow_s = gps.tow_s;
  return true;
}

}  // namespace boresight::ulog
