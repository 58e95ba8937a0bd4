#include "calib/imu/filter_inputs.h"

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "calib/geodesy/local_tangent_frame.h"

namespace boresight {
namespace {

constexpr int kMaxWarningsPerKind = 10;  // later ones are only counted (the counts are reported)

void Warn(FilterReport* report, int* issued, const std::string& text) {
  if (*issued < kMaxWarningsPerKind) report->warnings.push_back(text);
  if (*issued == kMaxWarningsPerKind) {
    report->warnings.push_back("further warnings of this kind are only counted");
  }
  ++*issued;
}

std::string Where(const char* stream, std::size_t index, double t_log_s) {
  std::ostringstream out;
  out << stream << " sample " << index << " (t_log_s " << t_log_s << ")";
  return out.str();
}

bool Finite(const Eigen::Vector3d& v) { return v.allFinite(); }

void SelectImu(const SensorLog& log, const AttitudeFilterOptions& options, FilterInputs* in,
               FilterReport* report) {
  int bad_warnings = 0;
  int gap_warnings = 0;
  in->imu.reserve(log.imu.size());
  for (std::size_t i = 0; i < log.imu.size(); ++i) {
    const ImuSample& s = log.imu[i];
    if (s.instance != options.imu_instance) {
      ++report->imu.other_instance;
      continue;
    }
    if (!std::isfinite(s.t_log_s) || !Finite(s.gyro_in_imu_rad_s) || !Finite(s.accel_in_imu_m_s2)) {
      ++report->imu.rejected;
      Warn(report, &bad_warnings, Where("IMU", i, s.t_log_s) + ": non-finite value, rejected");
      continue;
    }
    if (!in->imu.empty() && s.t_log_s <= in->imu.back().t_log_s) {
      ++report->imu.rejected;
      Warn(report, &bad_warnings,
           Where("IMU", i, s.t_log_s) + ": time does not increase, rejected");
      continue;
    }
    if (!in->imu.empty() && s.t_log_s - in->imu.back().t_log_s > options.max_imu_gap_s) {
      ++report->imu_gaps;
      Warn(report, &gap_warnings,
           Where("IMU", i, s.t_log_s) + ": gap of " +
               std::to_string(s.t_log_s - in->imu.back().t_log_s) + " s bridged");
    }
    in->imu.push_back(s);
  }
  report->imu.used = static_cast<std::int64_t>(in->imu.size());
  if (in->imu.size() < 2) {
    throw std::invalid_argument("attitude filter: fewer than two usable IMU samples of instance " +
                                std::to_string(options.imu_instance));
  }
}

void SelectMag(const SensorLog& log, const AttitudeFilterOptions& options, FilterInputs* in,
               FilterReport* report) {
  if (!options.use_magnetometer) return;
  int warnings = 0;
  for (std::size_t i = 0; i < log.mag.size(); ++i) {
    const MagSample& s = log.mag[i];
    if (s.instance != options.mag_instance) {
      ++report->mag.other_instance;
      continue;
    }
    if (!std::isfinite(s.t_log_s) || !Finite(s.mag_in_imu_gauss) ||
        s.mag_in_imu_gauss.squaredNorm() == 0.0) {
      ++report->mag.rejected;
      Warn(report, &warnings, Where("MAG", i, s.t_log_s) + ": non-finite or zero field, rejected");
      continue;
    }
    if (!in->mag.empty() && s.t_log_s <= in->mag.back().t_log_s) {
      ++report->mag.rejected;
      Warn(report, &warnings, Where("MAG", i, s.t_log_s) + ": time does not increase, rejected");
      continue;
    }
    in->mag.push_back(s);
  }
  report->mag.used = static_cast<std::int64_t>(in->mag.size());
}

double SigmaOr(double sigma, double fallback) {
  return std::isfinite(sigma) && sigma > 0.0 ? sigma : fallback;
}

void SelectGnss(const SensorLog& log, const AttitudeFilterOptions& options, FilterInputs* in,
                FilterReport* report) {
  if (!options.use_gnss && !options.use_gnss_course) return;
  int warnings = 0;
  std::optional<LocalTangentFrame> frame;
  for (std::size_t i = 0; i < log.gnss.size(); ++i) {
    const GnssSample& s = log.gnss[i];
    if (s.instance != options.gnss_instance) {
      ++report->gnss.other_instance;
      continue;
    }
    const double height_m = std::isfinite(s.h_ellipsoid_m) ? s.h_ellipsoid_m : s.h_msl_m;
    if (!std::isfinite(s.t_log_s) || s.fix_type < options.gnss_min_fix_type ||
        !std::isfinite(s.lat_deg) || !std::isfinite(s.lon_deg) || !std::isfinite(height_m) ||
        std::abs(s.lat_deg) > 90.0 || std::abs(s.lon_deg) > 360.0) {
      ++report->gnss.rejected;
      Warn(report, &warnings,
           Where("GNSS", i, s.t_log_s) + ": fix type " + std::to_string(s.fix_type) +
               " below the minimum or invalid position, rejected");
      continue;
    }
    if (!in->gnss.empty() && s.t_log_s <= in->gnss.back().t_log_s) {
      ++report->gnss.rejected;
      Warn(report, &warnings, Where("GNSS", i, s.t_log_s) + ": time does not increase, rejected");
      continue;
    }
    const Geodetic point{s.lat_deg, s.lon_deg, height_m};
    if (!frame) {
      frame.emplace(point);
      in->has_origin = true;
      in->origin = point;
    }
    FilterGnssFix fix;
    fix.t_log_s = s.t_log_s;
    fix.antenna_in_ned_m = frame->NedFromGeodetic(point);
    const double horizontal_m = SigmaOr(s.h_sigma_m, options.gnss_horizontal_sigma_m);
    fix.position_sigma_in_ned_m = {horizontal_m, horizontal_m,
                                   SigmaOr(s.v_sigma_m, options.gnss_vertical_sigma_m)};
    fix.has_velocity = Finite(s.velocity_in_ned_m_s);
    if (fix.has_velocity) fix.antenna_velocity_in_ned_m_s = s.velocity_in_ned_m_s;
    fix.ground_speed_m_s = s.ground_speed_m_s;
    fix.course_over_ground_rad = s.course_over_ground_rad;
    in->gnss.push_back(fix);
  }
  report->gnss.used = static_cast<std::int64_t>(in->gnss.size());
  report->has_origin = in->has_origin;
  report->origin = in->origin;
  if (options.use_gnss && in->gnss.empty()) {
    throw std::invalid_argument("attitude filter: use_gnss is set but no GNSS fix of instance " +
                                std::to_string(options.gnss_instance) + " is usable");
  }
}

}  // namespace

FilterInputs PrepareFilterInputs(const SensorLog& log, const AttitudeFilterOptions& options,
                                 FilterReport* report) {
  FilterInputs in;
  SelectImu(log, options, &in, report);
  SelectMag(log, options, &in, report);
  SelectGnss(log, options, &in, report);
  return in;
}

}  // namespace boresight
