// gnss.csv, the generic GNSS stream of loggers other than ArduPilot.
//
// Columns: t_log_s,gps_week,gps_tow_s,lat_deg,lon_deg,h_ellipsoid_m,h_sigma_m,v_sigma_m
//   t_log_s       logger clock, seconds (when the logger received or sampled the fix)   required
//   gps_week      GPS week (integer >= 0)                         optional column, may be empty
//   gps_tow_s     GPS seconds of week, 0 <= tow < 604800          give both or neither per row
//   lat_deg       WGS84 geodetic latitude, degrees, -90..90       required
//   lon_deg       WGS84 longitude, degrees, -180..180             required
//   h_ellipsoid_m height above the WGS84 ellipsoid, metres         required column, may be empty
//   h_sigma_m     horizontal 1-sigma, metres, > 0                 optional column, may be empty
//   v_sigma_m     vertical 1-sigma, metres, > 0                   optional column, may be empty
// An empty or missing gps time gives gps_week = -1; empty heights and sigmas become NaN. The file
// carries fixes only: fix_type is 3 (2 when the height is empty); h_msl_m, hdop, velocity, speed
// and course are NaN and num_satellites 0 (unknown). Syntax, unknown columns, time order and errors
// as for imu.csv (imu_csv.h, docs/sensor_csv.md).
#pragma once

#include <filesystem>
#include <istream>
#include <ostream>
#include <span>
#include <string>

#include "calib/imu/sensor_log.h"
#include "io/sensor_csv/sensor_csv_options.h"

namespace boresight {

SensorLog ReadGnssCsv(std::istream& in, const std::string& source_name,
                      const SensorCsvOptions& options = {});
SensorLog ReadGnssCsv(const std::filesystem::path& path, const SensorCsvOptions& options = {});

// Writes all eight columns; gps_week < 0 and NaN heights or sigmas become empty fields. Throws
// std::invalid_argument for a non-finite time, latitude or longitude, a gps_tow_s that is not
// finite while gps_week >= 0, or a sigma <= 0; std::runtime_error when the stream fails.
void WriteGnssCsv(std::ostream& out, std::span<const GnssSample> samples);

}  // namespace boresight
