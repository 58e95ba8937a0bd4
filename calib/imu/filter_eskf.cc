#include "calib/imu/filter_eskf.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include <Eigen/Cholesky>

#include "calib/geometry/rotation.h"
#include "calib/imu/filter_chi_square.h"
#include "calib/imu/filter_measurements.h"
#include "calib/imu/strapdown.h"

namespace boresight {

template <int N>
Eigen::Matrix<double, N, N> EpochProcessNoise(double dt_s, const AttitudeFilterOptions& options) {
  static_assert(N == kAttitudeStateSize || N == kNavigationStateSize);
  const GyroNoise& g = options.imu_noise.gyro;
  const AccelNoise& a = options.imu_noise.accel;
  const double tau_s = options.bias_correlation_time_s;
  Eigen::Matrix<double, N, N> q = Eigen::Matrix<double, N, N>::Zero();
  const Eigen::Matrix3d eye = Eigen::Matrix3d::Identity();
  const double gyro_white = g.noise_density_rad_s_sqrt_hz * g.noise_density_rad_s_sqrt_hz;
  const double accel_white = a.noise_density_m_s2_sqrt_hz * a.noise_density_m_s2_sqrt_hz;
  const double gyro_bias = g.bias_random_walk_rad_s2_sqrt_hz * g.bias_random_walk_rad_s2_sqrt_hz +
                           g.bias_instability_rad_s * g.bias_instability_rad_s / tau_s;
  const double accel_bias = a.bias_random_walk_m_s3_sqrt_hz * a.bias_random_walk_m_s3_sqrt_hz +
                            a.bias_instability_m_s2 * a.bias_instability_m_s2 / tau_s;
  q.template block<3, 3>(kAttitudeErrorIndex, kAttitudeErrorIndex) = gyro_white * dt_s * eye;
  q.template block<3, 3>(kGyroBiasErrorIndex, kGyroBiasErrorIndex) = gyro_bias * dt_s * eye;
  q.template block<3, 3>(kAccelBiasErrorIndex, kAccelBiasErrorIndex) = accel_bias * dt_s * eye;
  if constexpr (N == kNavigationStateSize) {
    q.template block<3, 3>(kVelocityErrorIndex, kVelocityErrorIndex) = accel_white * dt_s * eye;
    q.template block<3, 3>(kPositionErrorIndex, kPositionErrorIndex) =
        accel_white * dt_s * dt_s * dt_s / 3.0 * eye;
    q.template block<3, 3>(kVelocityErrorIndex, kPositionErrorIndex) =
        accel_white * dt_s * dt_s / 2.0 * eye;
    q.template block<3, 3>(kPositionErrorIndex, kVelocityErrorIndex) =
        accel_white * dt_s * dt_s / 2.0 * eye;
  }
  return q;
}

namespace {

template <int N>
class ForwardFilter {
 public:
  using Matrix = Eigen::Matrix<double, N, N>;
  using Vector = Eigen::Matrix<double, N, 1>;

  ForwardFilter(const FilterInputs& inputs, const AttitudeFilterOptions& options,
                FilterReport* report)
      : in_(inputs), options_(options), report_(report) {
    chi2_[1] = ChiSquareQuantile(1, options.gate_probability);
    chi2_[2] = ChiSquareQuantile(2, options.gate_probability);
    chi2_[3] = ChiSquareQuantile(3, options.gate_probability);
    report_->chi_square_threshold_1 = chi2_[1];
    report_->chi_square_threshold_3 = chi2_[3];
  }

  std::vector<FilterEpoch<N>> Run(const InitialAlignment& alignment) {
    const std::vector<ImuSample>& imu = in_.imu;
    const double t_first = imu.front().t_log_s;
    const double t_last = imu.back().t_log_s;
    const double span_s = t_last - t_first;
    epochs_.reserve(static_cast<std::size_t>(span_s / options_.epoch_interval_s) + in_.mag.size() +
                    in_.gnss.size() + 2);
    state_ = alignment.state;
    covariance_ = alignment.covariance.template topLeftCorner<N, N>();

    // Measurements before the first IMU sample cannot be applied.
    while (next_mag_ < in_.mag.size() && in_.mag[next_mag_].t_log_s < t_first) {
      ++report_->mag_heading.skipped;
      ++next_mag_;
    }
    while (next_gnss_ < in_.gnss.size() && in_.gnss[next_gnss_].t_log_s < t_first) {
      CountSkippedFix();
      ++next_gnss_;
    }
    gyro_corrected_ = imu.front().gyro_in_imu_rad_s - state_.gyro_bias_in_imu_rad_s;
    force_in_ned_ = SpecificForceInNed(imu.front());
    FilterEpoch<N> first;
    first.t_log_s = t_first;
    first.imu_index = 0;
    first.prior = state_;
    epoch_transition_ = ErrorTransition{};
    ApplyMeasurementsUpTo(t_first, imu.front());
    first.posterior = state_;
    first.covariance = covariance_;
    epochs_.push_back(first);

    for (std::size_t i = 1; i < imu.size(); ++i) {
      Step(imu[i - 1], imu[i]);
      const bool last = i + 1 == imu.size();
      if (last || epoch_transition_.dt_s >= options_.epoch_interval_s - 1e-9 ||
          NextMeasurementTime() <= imu[i].t_log_s) {
        CloseEpoch(i);
      }
    }
    // Measurements after the last IMU sample cannot be applied.
    report_->mag_heading.skipped += static_cast<std::int64_t>(in_.mag.size() - next_mag_);
    for (; next_gnss_ < in_.gnss.size(); ++next_gnss_) CountSkippedFix();
    report_->epochs = static_cast<std::int64_t>(epochs_.size());
    return std::move(epochs_);
  }

 private:
  Eigen::Vector3d SpecificForceInNed(const ImuSample& s) const {
    return state_.ned_from_imu * (s.accel_in_imu_m_s2 - state_.accel_bias_in_imu_m_s2);
  }

  double NextMeasurementTime() const {
    double t = std::numeric_limits<double>::infinity();
    if (next_mag_ < in_.mag.size()) t = std::min(t, in_.mag[next_mag_].t_log_s);
    if (next_gnss_ < in_.gnss.size()) t = std::min(t, in_.gnss[next_gnss_].t_log_s);
    return t;
  }

  void CountSkippedFix() {
    if (options_.use_gnss) {
      if (options_.use_gnss_position) ++report_->gnss_position.skipped;
      if (options_.use_gnss_velocity) ++report_->gnss_velocity.skipped;
    }
    if (options_.use_gnss_course) ++report_->gnss_course.skipped;
  }

  // Integrates the nominal state from sample `a` to sample `b` and accumulates Phi and the
  // levelling sums.
  void Step(const ImuSample& a, const ImuSample& b) {
    const double dt_s = b.t_log_s - a.t_log_s;
    const Eigen::Vector3d gyro_b = b.gyro_in_imu_rad_s - state_.gyro_bias_in_imu_rad_s;
    const Eigen::Vector3d phi_rad =
        RotationIncrementRad(gyro_corrected_, gyro_b, dt_s, options_.coning_correction);
    state_.ned_from_imu =
        (state_.ned_from_imu * QuaternionFromRotationVector(phi_rad)).normalized();
    gyro_corrected_ = gyro_b;
    const Eigen::Matrix3d ned_from_imu = state_.ned_from_imu.toRotationMatrix();
    const Eigen::Vector3d force_in_ned =
        ned_from_imu * (b.accel_in_imu_m_s2 - state_.accel_bias_in_imu_m_s2);
    if constexpr (N == kNavigationStateSize) {
      const Eigen::Vector3d accel_in_ned_m_s2 =
          0.5 * (force_in_ned_ + force_in_ned) + Eigen::Vector3d(0.0, 0.0, options_.gravity_m_s2);
      state_.position_in_ned_m +=
          state_.velocity_in_ned_m_s * dt_s + 0.5 * accel_in_ned_m_s2 * dt_s * dt_s;
      state_.velocity_in_ned_m_s += accel_in_ned_m_s2 * dt_s;
    }
    force_in_ned_ = force_in_ned;
    epoch_transition_.AddStep(dt_s, ned_from_imu, force_in_ned);
    force_sum_in_ned_ += ned_from_imu * b.accel_in_imu_m_s2;
    ned_from_imu_sum_ += ned_from_imu;
    ++samples_in_epoch_;
  }

  void CloseEpoch(std::size_t i) {
    const ImuSample& sample = in_.imu[i];
    const Matrix phi = epoch_transition_.template Dense<N>();
    // Fixed-size lazy products: no general matrix-matrix kernel for these small sizes.
    const Matrix phi_p = phi.lazyProduct(covariance_);
    covariance_ =
        phi_p.lazyProduct(phi.transpose()) + EpochProcessNoise<N>(epoch_transition_.dt_s, options_);
    FilterEpoch<N> epoch;
    epoch.t_log_s = sample.t_log_s;
    epoch.imu_index = static_cast<std::int64_t>(i);
    epoch.prior = state_;
    epoch.transition = epoch_transition_;
    current_index_ = i;
    if (options_.use_accel_leveling && samples_in_epoch_ > 0) UpdateLeveling();
    ApplyMeasurementsUpTo(sample.t_log_s, sample);
    epoch.posterior = state_;
    epoch.covariance = covariance_;
    epochs_.push_back(epoch);
    epoch_transition_ = ErrorTransition{};
    force_sum_in_ned_.setZero();
    ned_from_imu_sum_.setZero();
    samples_in_epoch_ = 0;
  }

  void ApplyMeasurementsUpTo(double t_log_s, const ImuSample& sample) {
    while (next_mag_ < in_.mag.size() && in_.mag[next_mag_].t_log_s <= t_log_s) {
      UpdateMagnetometer(in_.mag[next_mag_], t_log_s - in_.mag[next_mag_].t_log_s);
      ++next_mag_;
    }
    while (next_gnss_ < in_.gnss.size() && in_.gnss[next_gnss_].t_log_s <= t_log_s) {
      UpdateGnss(in_.gnss[next_gnss_], t_log_s - in_.gnss[next_gnss_].t_log_s);
      ++next_gnss_;
    }
    force_in_ned_ = SpecificForceInNed(sample);
    gyro_corrected_ = sample.gyro_in_imu_rad_s - state_.gyro_bias_in_imu_rad_s;
  }

  // Returns false when the update was gated out. With heading_only the gain is restricted to the
  // yaw error and the gyro biases (rows of roll/pitch, accelerometer bias, velocity and position
  // set to zero) and the covariance is updated in Joseph form, which is exact for any gain.
  template <int M>
  bool Update(const Eigen::Matrix<double, M, 1>& residual,
              const Eigen::Matrix<double, M, kNavigationStateSize>& jacobian,
              const Eigen::Matrix<double, M, M>& noise, UpdateCounts* counts,
              bool heading_only = false) {
    const Eigen::Matrix<double, M, N> h = jacobian.template leftCols<N>();
    const Eigen::Matrix<double, N, M> pht = covariance_ * h.transpose();
    const Eigen::Matrix<double, M, M> s = h * pht + noise;
    const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(s);
    if (llt.info() != Eigen::Success) {
      ++counts->rejected_gate;
      return false;
    }
    const double d2 = residual.dot(llt.solve(residual));
    if (!(d2 <= chi2_[M])) {
      ++counts->rejected_gate;
      return false;
    }
    Eigen::Matrix<double, N, M> gain = llt.solve(pht.transpose()).transpose();
    if (heading_only) {
      for (int row = 0; row < N; ++row) {
        const bool keep = row == kAttitudeErrorIndex + 2 ||
                          (row >= kGyroBiasErrorIndex && row < kGyroBiasErrorIndex + 3);
        if (!keep) gain.row(row).setZero();
      }
      const Matrix a = Matrix::Identity() - gain.lazyProduct(h);
      const Matrix a_p = a.lazyProduct(covariance_);
      covariance_ = a_p.lazyProduct(a.transpose()) + gain * noise * gain.transpose();
    } else {
      covariance_ -= gain * pht.transpose();
    }
    covariance_ = 0.5 * (covariance_ + covariance_.transpose()).eval();
    const Vector delta = gain * residual;
    state_ = InjectError<N>(state_, delta);
    ++counts->used;
    return true;
  }

  void UpdateLeveling() {
    const double n = samples_in_epoch_;
    const Eigen::Vector3d mean_force = force_sum_in_ned_ / n;
    const Eigen::Matrix3d mean_rotation = ned_from_imu_sum_ / n;
    const double deviation =
        std::abs((mean_force - mean_rotation * state_.accel_bias_in_imu_m_s2).norm() -
                 options_.gravity_m_s2);
    const double t_log_s = in_.imu[current_index_].t_log_s;
    if (deviation > options_.accel_norm_gate_m_s2) {
      ++report_->accel_leveling.rejected_dynamic;
      last_leveling_rejection_s_ = t_log_s;
      return;
    }
    if (t_log_s - last_leveling_rejection_s_ < options_.accel_holdoff_s) {
      ++report_->accel_leveling.skipped;
      return;
    }
    const double density = options_.imu_noise.accel.noise_density_m_s2_sqrt_hz;
    const double relative = deviation / options_.accel_norm_scale_m_s2;
    const double variance = (density * density / epoch_transition_.dt_s +
                             options_.accel_motion_sigma_m_s2 * options_.accel_motion_sigma_m_s2) *
                            (1.0 + relative * relative);
    const Residual3 r = GravityResidual(mean_force, mean_rotation, state_, options_.gravity_m_s2);
    if (!Update<3>(r.residual, r.jacobian, variance * Eigen::Matrix3d::Identity(),
                   &report_->accel_leveling)) {
      last_leveling_rejection_s_ = t_log_s;
    }
  }

  // `late_s`: how long before the current IMU sample the measurement was taken; the sample is
  // carried forward to it (field rotated with the gyro, antenna moved with the velocity).
  void UpdateMagnetometer(const MagSample& m, double late_s) {
    const Eigen::Vector3d mag_now_in_imu =
        QuaternionFromRotationVector(-gyro_corrected_ * late_s) * m.mag_in_imu_gauss;
    const MagneticHeadingResidual r =
        MagneticHeadingResidualOf(mag_now_in_imu, state_, options_.magnetic_declination_rad);
    if (r.horizontal_ratio < options_.mag_min_horizontal_ratio) {
      ++report_->mag_heading.skipped;
      return;
    }
    const double sigma = options_.mag_heading_sigma_rad;
    Update<1>(Eigen::Matrix<double, 1, 1>(r.heading.residual), r.heading.jacobian,
              Eigen::Matrix<double, 1, 1>(sigma * sigma), &report_->mag_heading,
              !options_.heading_corrects_tilt);
  }

  void UpdateGnss(const FilterGnssFix& fix, double late_s) {
    if constexpr (N == kNavigationStateSize) {
      if (options_.use_gnss && options_.use_gnss_velocity) {
        if (fix.has_velocity) {
          const Residual3 r = GnssVelocityResidual(fix.antenna_velocity_in_ned_m_s, state_,
                                                   gyro_corrected_, options_.antenna_in_imu_m);
          const double s = options_.gnss_velocity_sigma_m_s;
          Update<3>(r.residual, r.jacobian, s * s * Eigen::Matrix3d::Identity(),
                    &report_->gnss_velocity);
        } else {
          ++report_->gnss_velocity.skipped;
        }
      }
      if (options_.use_gnss && options_.use_gnss_position) {
        const Eigen::Vector3d antenna_now_in_ned_m =
            fix.antenna_in_ned_m + state_.velocity_in_ned_m_s * late_s;
        const Residual3 r =
            GnssPositionResidual(antenna_now_in_ned_m, state_, options_.antenna_in_imu_m);
        const Eigen::Matrix3d noise = fix.position_sigma_in_ned_m.cwiseAbs2().asDiagonal();
        Update<3>(r.residual, r.jacobian, noise, &report_->gnss_position);
      }
    }
    if (options_.use_gnss_course) UpdateCourse(fix);
  }

  void UpdateCourse(const FilterGnssFix& fix) {
    const double yaw_rate_rad_s = (state_.ned_from_imu * gyro_corrected_).z();
    if (!std::isfinite(fix.ground_speed_m_s) || !std::isfinite(fix.course_over_ground_rad) ||
        fix.ground_speed_m_s < options_.course_min_speed_m_s ||
        std::abs(yaw_rate_rad_s) > options_.course_max_yaw_rate_rad_s) {
      ++report_->gnss_course.skipped;
      return;
    }
    const double speed_sigma = options_.gnss_velocity_sigma_m_s / fix.ground_speed_m_s;
    const double variance =
        options_.course_sigma_rad * options_.course_sigma_rad + speed_sigma * speed_sigma;
    const Residual1 r = HeadingResidual(fix.course_over_ground_rad, state_);
    Update<1>(Eigen::Matrix<double, 1, 1>(r.residual), r.jacobian,
              Eigen::Matrix<double, 1, 1>(variance), &report_->gnss_course,
              !options_.heading_corrects_tilt);
  }

  const FilterInputs& in_;
  const AttitudeFilterOptions& options_;
  FilterReport* report_;
  double chi2_[4] = {0.0, 0.0, 0.0, 0.0};

  NominalState state_;
  Matrix covariance_ = Matrix::Zero();
  ErrorTransition epoch_transition_;
  Eigen::Vector3d gyro_corrected_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_in_ned_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_sum_in_ned_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d ned_from_imu_sum_ = Eigen::Matrix3d::Zero();
  int samples_in_epoch_ = 0;
  std::size_t current_index_ = 0;
  double last_leveling_rejection_s_ = -std::numeric_limits<double>::infinity();
  std::size_t next_mag_ = 0;
  std::size_t next_gnss_ = 0;
  std::vector<FilterEpoch<N>> epochs_;
};

}  // namespace

template <int N>
std::vector<FilterEpoch<N>> RunForwardFilter(const FilterInputs& inputs,
                                             const InitialAlignment& alignment,
                                             const AttitudeFilterOptions& options,
                                             FilterReport* report) {
  report->state_size = N;
  ForwardFilter<N> filter(inputs, options, report);
  return filter.Run(alignment);
}

template Eigen::Matrix<double, kAttitudeStateSize, kAttitudeStateSize>
EpochProcessNoise<kAttitudeStateSize>(double, const AttitudeFilterOptions&);
template Eigen::Matrix<double, kNavigationStateSize, kNavigationStateSize>
EpochProcessNoise<kNavigationStateSize>(double, const AttitudeFilterOptions&);
template std::vector<FilterEpoch<kAttitudeStateSize>> RunForwardFilter<kAttitudeStateSize>(
    const FilterInputs&, const InitialAlignment&, const AttitudeFilterOptions&, FilterReport*);
template std::vector<FilterEpoch<kNavigationStateSize>> RunForwardFilter<kNavigationStateSize>(
    const FilterInputs&, const InitialAlignment&, const AttitudeFilterOptions&, FilterReport*);

}  // namespace boresight
