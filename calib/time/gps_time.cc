#include "calib/time/gps_time.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "calib/time/leap_seconds.h"

namespace boresight {

bool IsValidGpsWeekTow(int week, double tow_s) {
  return week >= 0 && std::isfinite(tow_s) && tow_s >= 0.0 &&
         tow_s < static_cast<double>(kGpsSecondsPerWeek);
}

std::int64_t GpsNsFromWeekTow(int week, double tow_s) {
  if (!IsValidGpsWeekTow(week, tow_s)) {
    std::ostringstream text;
    text << "GPS time: week " << week << ", tow " << tow_s
         << " s is invalid (week >= 0, tow in [0, 604800) s)";
    throw std::invalid_argument(text.str());
  }
  return static_cast<std::int64_t>(week) * kGpsSecondsPerWeek * kNsPerSecond +
         std::llround(tow_s * 1e9);
}

GpsWeekTow WeekTowFromGpsNs(std::int64_t t_gps_ns) {
  if (t_gps_ns < 0) {
    throw std::out_of_range("GPS time: " + std::to_string(t_gps_ns) +
                            " ns is before the GPS epoch");
  }
  constexpr std::int64_t kNsPerWeek = kGpsSecondsPerWeek * kNsPerSecond;
  GpsWeekTow result;
  result.week = static_cast<int>(t_gps_ns / kNsPerWeek);
  result.tow_s = static_cast<double>(t_gps_ns % kNsPerWeek) * 1e-9;
  return result;
}

std::int64_t UtcNsFromGpsNs(std::int64_t t_gps_ns) {
  const int gps_minus_utc_s = GpsMinusUtcSecondsAtGpsTime(t_gps_ns);
  return t_gps_ns + kGpsEpochUtcNs - gps_minus_utc_s * kNsPerSecond;
}

std::int64_t GpsNsFromUtcNs(std::int64_t t_utc_ns) {
  const int gps_minus_utc_s = GpsMinusUtcSeconds(t_utc_ns);
  return t_utc_ns - kGpsEpochUtcNs + gps_minus_utc_s * kNsPerSecond;
}

std::int64_t UtcNsFromGpsWeekTow(int week, double tow_s) {
  return UtcNsFromGpsNs(GpsNsFromWeekTow(week, tow_s));
}

GpsWeekTow GpsWeekTowFromUtcNs(std::int64_t t_utc_ns) {
  return WeekTowFromGpsNs(GpsNsFromUtcNs(t_utc_ns));
}

}  // namespace boresight
