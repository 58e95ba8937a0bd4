// Selection and checking of the sensor streams of a SensorLog for the attitude filter: one IMU,
// magnetometer and GNSS instance each; samples with non-finite values or a time that does not
// increase are rejected, counted and warned about (by index and time); GNSS fixes are converted
// to antenna positions in a local ned frame at the first fix used.
//
// Frames: `imu`, `ned` (north-east-down at the origin, metres). Clock: `log` (t_log_s).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "calib/geodesy/geodetic.h"
#include "calib/imu/filter_options.h"
#include "calib/imu/filter_result.h"
#include "calib/imu/sensor_log.h"

namespace boresight {

struct FilterGnssFix {
  double t_log_s = 0.0;
  Eigen::Vector3d antenna_in_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_sigma_in_ned_m = Eigen::Vector3d::Zero();  // north, east, down
  bool has_velocity = false;
  Eigen::Vector3d antenna_velocity_in_ned_m_s = Eigen::Vector3d::Zero();
  double ground_speed_m_s = 0.0;        // NaN when the fix has none
  double course_over_ground_rad = 0.0;  // NaN when the fix has none
};

struct FilterInputs {
  std::vector<ImuSample> imu;       // strictly increasing t_log_s, finite
  std::vector<MagSample> mag;       // empty unless use_magnetometer
  std::vector<FilterGnssFix> gnss;  // empty unless use_gnss or use_gnss_course
  bool has_origin = false;
  Geodetic origin;  // the first fix used: lat/lon, height (ellipsoidal, else MSL)
};

// Fills report->imu, mag, gnss, imu_gaps, origin and warnings. Throws std::invalid_argument when
// fewer than two usable IMU samples remain, or when use_gnss is set and no fix is usable.
FilterInputs PrepareFilterInputs(const SensorLog& log, const AttitudeFilterOptions& options,
                                 FilterReport* report);

}  // namespace boresight
