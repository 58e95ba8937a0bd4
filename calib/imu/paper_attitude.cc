#include "calib/imu/paper_attitude.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace boresight {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Longest time a single heading sample may stand for (a sample after a long pause must not jump).
constexpr double kMaxHeadingStepS = 1.0;

double Gain(double dt_s, double time_constant_s) {
  return std::clamp(dt_s / time_constant_s, 0.0, 1.0);
}

// Turns the attitude about ned down so that its yaw moves by `yaw_change_rad`.
Eigen::Quaterniond TurnYaw(const Eigen::Quaterniond& ned_from_imu, double yaw_change_rad) {
  return (Eigen::Quaterniond(Eigen::AngleAxisd(yaw_change_rad, Eigen::Vector3d::UnitZ())) *
          ned_from_imu)
      .normalized();
}

void CheckOptions(const PaperAttitudeOptions& o) {
  const bool ok = o.gravity_m_s2 > 0.0 && o.accel_gate_m_s2 >= 0.0 && o.gyro_gate_rad_s >= 0.0 &&
                  o.tilt_time_constant_s > 0.0 && o.mag_time_constant_s > 0.0 &&
                  o.course_time_constant_s > 0.0 && o.course_speed_gate_m_s >= 0.0 &&
                  o.mag_norm_gate > 0.0 && o.output_every_n_samples >= 1;
  if (!ok) {
    throw std::invalid_argument(
        "PaperAttitudeBaseline: gravity, time constants, mag_norm_gate and output_every_n_samples "
        "must be positive, gates non-negative");
  }
}

}  // namespace

YawPitchRoll LevelFromSpecificForce(const Eigen::Vector3d& accel_in_imu_m_s2) {
  if (!accel_in_imu_m_s2.allFinite() || accel_in_imu_m_s2.norm() <= 0.0) {
    throw std::invalid_argument("LevelFromSpecificForce: specific force is zero or not finite");
  }
  const Eigen::Vector3d& f = accel_in_imu_m_s2;
  YawPitchRoll angles;
  angles.pitch_rad = std::atan2(f.x(), std::hypot(f.y(), f.z()));
  angles.roll_rad = std::atan2(-f.y(), -f.z());
  return angles;
}

double TiltCompensatedYawRad(const Eigen::Vector3d& mag_in_imu_gauss, double roll_rad,
                             double pitch_rad, double declination_rad) {
  const Eigen::Vector3d level = RotY(pitch_rad) * RotX(roll_rad) * mag_in_imu_gauss;
  if (!level.allFinite() || std::hypot(level.x(), level.y()) <= 0.0) {
    throw std::invalid_argument("TiltCompensatedYawRad: no horizontal magnetic field");
  }
  return WrapTo2PiRad(std::atan2(-level.y(), level.x()) + declination_rad);
}

InitialAlignment AlignFromStatic(const Eigen::Vector3d& mean_accel_in_imu_m_s2,
                                 const std::optional<Eigen::Vector3d>& mean_mag_in_imu_gauss,
                                 const AlignmentOptions& options) {
  InitialAlignment alignment;
  alignment.angles = LevelFromSpecificForce(mean_accel_in_imu_m_s2);
  if (options.given_yaw_rad.has_value()) {
    alignment.angles.yaw_rad = WrapTo2PiRad(*options.given_yaw_rad);
    alignment.yaw_source = YawSource::kGiven;
  } else if (mean_mag_in_imu_gauss.has_value()) {
    alignment.angles.yaw_rad =
        TiltCompensatedYawRad(*mean_mag_in_imu_gauss, alignment.angles.roll_rad,
                              alignment.angles.pitch_rad, options.declination_rad);
    alignment.yaw_source = YawSource::kMagnetometer;
  }
  alignment.ned_from_imu = Eigen::Quaterniond(NedFromBody(alignment.angles)).normalized();
  return alignment;
}

PaperAttitudeBaseline::PaperAttitudeBaseline(const PaperAttitudeOptions& options)
    : options_(options) {
  CheckOptions(options_);
}

PaperAttitudeResult PaperAttitudeBaseline::Run(const SensorLog& log) const {
  const PaperAttitudeOptions& o = options_;
  PaperAttitudeResult result;
  PaperAttitudeReport& report = result.report;

  // The chosen IMU instance, strictly increasing in time, calibrated.
  std::vector<ImuSample> imu;
  imu.reserve(log.imu.size());
  for (const ImuSample& sample : log.imu) {
    if (sample.instance != o.imu_instance) {
      ++report.imu_samples_other_instance;
      continue;
    }
    if (!imu.empty() && !(sample.t_log_s > imu.back().t_log_s)) {
      ++report.imu_samples_out_of_order;
      continue;
    }
    imu.push_back(o.imu_calibration ? ApplyImuCalibration(*o.imu_calibration, sample) : sample);
  }
  if (report.imu_samples_out_of_order > 0) {
    report.warnings.push_back(std::to_string(report.imu_samples_out_of_order) +
                              " IMU samples not after their predecessor were skipped");
  }
  if (imu.empty()) throw std::runtime_error("PaperAttitudeBaseline: no IMU sample");

  std::vector<Eigen::Vector3d> mag_in_imu_gauss;
  std::vector<double> mag_t_log_s;
  for (const MagSample& sample : log.mag) {
    if (sample.instance != o.mag_instance) continue;
    mag_t_log_s.push_back(sample.t_log_s);
    mag_in_imu_gauss.push_back(
        o.mag_calibration ? ApplyMagCalibration(*o.mag_calibration, sample.mag_in_imu_gauss)
                          : sample.mag_in_imu_gauss);
  }

  // Start: the first static period, or the given attitude at the first sample.
  std::size_t start = 0;
  Eigen::Vector3d gyro_bias_in_imu_rad_s = Eigen::Vector3d::Zero();
  if (o.initial_ned_from_imu.has_value()) {
    report.alignment.ned_from_imu = o.initial_ned_from_imu->normalized();
    report.alignment.angles = YawPitchRollFromNedFromBody(report.alignment.ned_from_imu.matrix());
    report.alignment.yaw_source = YawSource::kGiven;
    report.alignment_start_t_log_s = report.alignment_end_t_log_s = imu.front().t_log_s;
  } else {
    StaticDetectionOptions detection = o.static_detection;
    detection.imu_instance = o.imu_instance;
    const StaticDetectionResult found = DetectStaticIntervals(imu, detection);
    if (found.intervals.empty()) {
      throw std::runtime_error(
          "PaperAttitudeBaseline: no static period of at least " +
          std::to_string(detection.min_duration_s) +
          " s for the initial alignment; give initial_ned_from_imu or relax static_detection");
    }
    const StaticInterval& rest = found.intervals.front();
    std::optional<Eigen::Vector3d> mean_mag;
    if (o.use_magnetometer) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      int count = 0;
      for (std::size_t i = 0; i < mag_t_log_s.size(); ++i) {
        if (mag_t_log_s[i] >= rest.start_t_log_s && mag_t_log_s[i] <= rest.end_t_log_s) {
          sum += mag_in_imu_gauss[i];
          ++count;
        }
      }
      if (count > 0) mean_mag = sum / count;
    }
    report.alignment = AlignFromStatic(rest.mean_accel_in_imu_m_s2, mean_mag, o.alignment);
    if (report.alignment.yaw_source == YawSource::kNone) {
      report.warnings.push_back(
          "no magnetometer and no given yaw at the alignment: yaw starts at 0");
    }
    if (o.estimate_gyro_bias) gyro_bias_in_imu_rad_s = rest.mean_gyro_in_imu_rad_s;
    start = rest.first_index;
    report.alignment_start_t_log_s = rest.start_t_log_s;
    report.alignment_end_t_log_s = rest.end_t_log_s;
  }
  report.gyro_bias_in_imu_rad_s = gyro_bias_in_imu_rad_s;
  report.imu_samples_before_start = static_cast<std::int64_t>(start);

  Strapdown strapdown(o.strapdown);
  strapdown.Reset(imu[start].t_log_s, report.alignment.ned_from_imu,
                  imu[start].gyro_in_imu_rad_s - gyro_bias_in_imu_rad_s);

  // Streams are consumed up to each IMU time; later corrections use the attitude at that time.
  std::size_t next_mag = static_cast<std::size_t>(
      std::upper_bound(mag_t_log_s.begin(), mag_t_log_s.end(), imu[start].t_log_s) -
      mag_t_log_s.begin());
  double last_mag_t_log_s = imu[start].t_log_s;
  std::size_t next_gnss = 0;
  while (next_gnss < log.gnss.size() && log.gnss[next_gnss].t_log_s <= imu[start].t_log_s) {
    ++next_gnss;
  }
  double last_course_t_log_s = imu[start].t_log_s;

  AttitudeSample out;
  out.attitude_covariance_in_ned_rad2.setConstant(kNan);
  out.gyro_bias_in_imu_rad_s = gyro_bias_in_imu_rad_s;
  result.series.Reserve((imu.size() - start) / static_cast<std::size_t>(o.output_every_n_samples) +
                        1);
  const Eigen::Vector3d down_in_ned = Eigen::Vector3d::UnitZ();

  for (std::size_t k = start; k < imu.size(); ++k) {
    const double t_log_s = imu[k].t_log_s;
    const Eigen::Vector3d gyro_in_imu_rad_s = imu[k].gyro_in_imu_rad_s - gyro_bias_in_imu_rad_s;
    double dt_s = 0.0;
    if (k > start) {
      dt_s = t_log_s - strapdown.t_log_s();
      if (dt_s > o.strapdown.max_step_s) {
        ++report.gaps;
        report.warnings.push_back("IMU gap of " + std::to_string(dt_s) + " s before t_log_s " +
                                  std::to_string(t_log_s) + ": attitude held across it");
        strapdown.Reset(t_log_s, strapdown.ned_from_imu(), gyro_in_imu_rad_s);
        dt_s = 0.0;
      } else {
        strapdown.Update(t_log_s, gyro_in_imu_rad_s);
      }
    }
    ++report.imu_samples_used;

    // Tilt from the accelerometer, gated.
    const Eigen::Vector3d& f = imu[k].accel_in_imu_m_s2;
    const double f_norm = f.norm();
    if (dt_s > 0.0) {
      if (!(std::abs(f_norm - o.gravity_m_s2) < o.accel_gate_m_s2)) {
        ++report.tilt_rejected_accel_gate;
      } else if (!(gyro_in_imu_rad_s.norm() < o.gyro_gate_rad_s)) {
        ++report.tilt_rejected_gyro_gate;
      } else {
        const Eigen::Vector3d measured_down_in_ned = strapdown.ned_from_imu() * (-f / f_norm);
        const Eigen::Vector3d axis = measured_down_in_ned.cross(down_in_ned);
        const double angle_rad = std::atan2(axis.norm(), measured_down_in_ned.dot(down_in_ned));
        if (axis.norm() > 0.0) {
          const Eigen::Vector3d correction_in_ned_rad =
              Gain(dt_s, o.tilt_time_constant_s) * angle_rad * axis.normalized();
          strapdown.SetNedFromImu(QuaternionFromRotationVector(correction_in_ned_rad) *
                                  strapdown.ned_from_imu());
        }
        ++report.tilt_updates;
      }
    }

    // Heading from the magnetometer.
    for (; next_mag < mag_t_log_s.size() && mag_t_log_s[next_mag] <= t_log_s; ++next_mag) {
      if (!o.use_magnetometer) continue;
      const Eigen::Vector3d& m = mag_in_imu_gauss[next_mag];
      if (o.mag_calibration &&
          std::abs(m.norm() / o.mag_calibration->field_strength_gauss - 1.0) > o.mag_norm_gate) {
        ++report.mag_rejected;
        continue;
      }
      const YawPitchRoll current =
          YawPitchRollFromNedFromBody(strapdown.ned_from_imu().toRotationMatrix());
      double yaw_mag_rad = 0.0;
      try {
        yaw_mag_rad = TiltCompensatedYawRad(m, current.roll_rad, current.pitch_rad,
                                            o.alignment.declination_rad);
      } catch (const std::invalid_argument&) {
        ++report.mag_rejected;
        continue;
      }
      const double gain = Gain(std::min(mag_t_log_s[next_mag] - last_mag_t_log_s, kMaxHeadingStepS),
                               o.mag_time_constant_s);
      last_mag_t_log_s = mag_t_log_s[next_mag];
      strapdown.SetNedFromImu(
          TurnYaw(strapdown.ned_from_imu(), gain * WrapToPiRad(yaw_mag_rad - current.yaw_rad)));
      ++report.mag_updates;
    }

    // Heading from the GNSS course over ground, only when moving.
    for (; next_gnss < log.gnss.size() && log.gnss[next_gnss].t_log_s <= t_log_s; ++next_gnss) {
      const GnssSample& fix = log.gnss[next_gnss];
      if (!o.use_course || fix.instance != o.gnss_instance) continue;
      if (fix.fix_type < o.min_fix_type || !std::isfinite(fix.course_over_ground_rad)) {
        ++report.course_rejected_fix;
        continue;
      }
      if (!(fix.ground_speed_m_s >= o.course_speed_gate_m_s)) {
        ++report.course_rejected_speed;
        continue;
      }
      const YawPitchRoll current =
          YawPitchRollFromNedFromBody(strapdown.ned_from_imu().toRotationMatrix());
      const double yaw_course_rad = fix.course_over_ground_rad + o.course_to_yaw_offset_rad;
      const double gain = Gain(std::min(fix.t_log_s - last_course_t_log_s, kMaxHeadingStepS),
                               o.course_time_constant_s);
      last_course_t_log_s = fix.t_log_s;
      strapdown.SetNedFromImu(
          TurnYaw(strapdown.ned_from_imu(), gain * WrapToPiRad(yaw_course_rad - current.yaw_rad)));
      ++report.course_updates;
    }

    if ((k - start) % static_cast<std::size_t>(o.output_every_n_samples) == 0) {
      out.t_log_s = t_log_s;
      out.ned_from_imu = strapdown.ned_from_imu();
      result.series.Append(out);
    }
  }
  return result;
}

}  // namespace boresight
