// The common SensorLog (calib/imu/sensor_log.h) of an NMEA stream, for the steps that take any
// logger's output.
//
// Clock: an NMEA logger has no clock of its own, so the log clock is UTC here:
// t_log_s = seconds since 1970-01-01T00:00:00 UTC (POSIX, t_utc_ns / 1e9), the fix's own time.
// Each gnss sample also carries that time as GPS time (gps_week, gps_tow_s), converted from UTC
// with the leap-second table (calib/time/gps_time.h: GpsWeekTowFromUtcNs; 2018-05-05T23:59:42
// UTC is week 2000, tow 0 s). Samples dated before the GPS epoch (1980-01-06) keep
// gps_week = -1 and are counted in report.warnings. Records without a date (no
// RMC or ZDA in the stream) cannot be placed on this clock and are left out; every left-out record
// is counted in report.warnings.
//
// gnss: one sample per UTC epoch from the valid GGA and RMC fixes of that epoch (same time to
//   1 ms): position, heights, quality, satellites and HDOP from GGA; ground speed, course and the
//   horizontal velocity (down component NaN) from RMC. fix_type from GGA quality (1 GPS -> 3,
//   2 DGPS -> 4, 3 PPS -> 3, 4 RTK fixed -> 6, 5 RTK float -> 5, 6 estimated -> 2); an
//   RMC-only epoch -> 2.
//   Unknown values are NaN.
// onboard_attitude: PTNTHPR and PASHR records with heading, pitch and roll all present (PTNTHPR:
//   all three statuses M, N or O): yaw = heading, as the device reports it.
// triggers: flash lines, source "flash", sequence = 1-based number of the flash line in the log.
#pragma once

#include "calib/imu/geotagger_stream.h"
#include "calib/imu/sensor_log.h"

namespace boresight {

SensorLog SensorLogFromGeotaggerStream(const GeotaggerStream& stream, const ReadReport& report);

}  // namespace boresight
