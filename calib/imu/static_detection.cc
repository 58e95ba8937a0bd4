#include "calib/imu/static_detection.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace boresight {
namespace {

// Running sums of one instance's samples, shifted by the first sample to keep the variance well
// conditioned.
struct PrefixSums {
  std::vector<Eigen::Vector3d> gyro, gyro_sq, accel, accel_sq;
  Eigen::Vector3d gyro_ref = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_ref = Eigen::Vector3d::Zero();
};

double TotalStd(const Eigen::Vector3d& sum, const Eigen::Vector3d& sum_sq, double n) {
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Vector3d variance = (sum_sq / n - mean.cwiseProduct(mean)).cwiseMax(0.0);
  return std::sqrt(variance.sum());
}

}  // namespace

StaticInterval SummariseInterval(const std::vector<ImuSample>& imu, std::size_t first_index,
                                 std::size_t end_index, int imu_instance) {
  StaticInterval interval;
  interval.first_index = first_index;
  interval.end_index = end_index;
  Eigen::Vector3d gyro_sum = Eigen::Vector3d::Zero(), accel_sum = Eigen::Vector3d::Zero();
  for (std::size_t i = first_index; i < end_index && i < imu.size(); ++i) {
    if (imu[i].instance != imu_instance) continue;
    if (interval.sample_count == 0) interval.start_t_log_s = imu[i].t_log_s;
    interval.end_t_log_s = imu[i].t_log_s;
    gyro_sum += imu[i].gyro_in_imu_rad_s;
    accel_sum += imu[i].accel_in_imu_m_s2;
    ++interval.sample_count;
  }
  if (interval.sample_count == 0) {
    throw std::invalid_argument(
        "SummariseInterval: no sample of instance " + std::to_string(imu_instance) + " in [" +
        std::to_string(first_index) + ", " + std::to_string(end_index) + ")");
  }
  const double n = static_cast<double>(interval.sample_count);
  interval.mean_gyro_in_imu_rad_s = gyro_sum / n;
  interval.mean_accel_in_imu_m_s2 = accel_sum / n;
  Eigen::Vector3d gyro_sq = Eigen::Vector3d::Zero(), accel_sq = Eigen::Vector3d::Zero();
  for (std::size_t i = first_index; i < end_index && i < imu.size(); ++i) {
    if (imu[i].instance != imu_instance) continue;
    gyro_sq += (imu[i].gyro_in_imu_rad_s - interval.mean_gyro_in_imu_rad_s).cwiseAbs2();
    accel_sq += (imu[i].accel_in_imu_m_s2 - interval.mean_accel_in_imu_m_s2).cwiseAbs2();
  }
  if (interval.sample_count > 1) {
    interval.gyro_std_in_imu_rad_s = (gyro_sq / (n - 1.0)).cwiseSqrt();
    interval.accel_std_in_imu_m_s2 = (accel_sq / (n - 1.0)).cwiseSqrt();
  }
  return interval;
}

StaticDetectionResult DetectStaticIntervals(const std::vector<ImuSample>& imu,
                                            const StaticDetectionOptions& options) {
  if (!(options.window_s > 0.0) || !(options.gyro_std_threshold_rad_s > 0.0) ||
      !(options.accel_std_threshold_m_s2 > 0.0) || !(options.max_gap_s > 0.0) ||
      !(options.max_mean_gyro_rad_s > 0.0) || !(options.min_duration_s >= 0.0)) {
    throw std::invalid_argument("DetectStaticIntervals: window, thresholds and gap must be > 0");
  }
  StaticDetectionResult result;
  // Indices of the chosen instance, in time order.
  std::vector<std::size_t> index;
  index.reserve(imu.size());
  for (std::size_t i = 0; i < imu.size(); ++i) {
    if (imu[i].instance != options.imu_instance) {
      ++result.samples_of_other_instances;
      continue;
    }
    if (!index.empty() && !(imu[i].t_log_s > imu[index.back()].t_log_s)) {
      throw std::invalid_argument("DetectStaticIntervals: IMU sample " + std::to_string(i) +
                                  " (t_log_s " + std::to_string(imu[i].t_log_s) +
                                  ") is not after the previous one");
    }
    index.push_back(i);
  }
  const std::size_t n = index.size();
  if (n == 0) return result;

  // Segments without gaps; the window never crosses a gap.
  std::vector<std::size_t> segment(n, 0);
  for (std::size_t k = 1; k < n; ++k) {
    const bool gap = imu[index[k]].t_log_s - imu[index[k - 1]].t_log_s > options.max_gap_s;
    if (gap) ++result.gaps;
    segment[k] = segment[k - 1] + (gap ? 1 : 0);
  }

  PrefixSums sums;
  sums.gyro_ref = imu[index[0]].gyro_in_imu_rad_s;
  sums.accel_ref = imu[index[0]].accel_in_imu_m_s2;
  sums.gyro.assign(n + 1, Eigen::Vector3d::Zero());
  sums.gyro_sq.assign(n + 1, Eigen::Vector3d::Zero());
  sums.accel.assign(n + 1, Eigen::Vector3d::Zero());
  sums.accel_sq.assign(n + 1, Eigen::Vector3d::Zero());
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d g = imu[index[k]].gyro_in_imu_rad_s - sums.gyro_ref;
    const Eigen::Vector3d a = imu[index[k]].accel_in_imu_m_s2 - sums.accel_ref;
    sums.gyro[k + 1] = sums.gyro[k] + g;
    sums.gyro_sq[k + 1] = sums.gyro_sq[k] + g.cwiseAbs2();
    sums.accel[k + 1] = sums.accel[k] + a;
    sums.accel_sq[k + 1] = sums.accel_sq[k] + a.cwiseAbs2();
  }

  std::vector<bool> is_static(n, false);
  std::size_t lo = 0, hi = 0;  // window [lo, hi)
  const double half_window_s = 0.5 * options.window_s;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = imu[index[k]].t_log_s;
    while (lo < k && (t - imu[index[lo]].t_log_s > half_window_s || segment[lo] != segment[k])) {
      ++lo;
    }
    if (hi < k + 1) hi = k + 1;
    while (hi < n && segment[hi] == segment[k] && imu[index[hi]].t_log_s - t <= half_window_s) {
      ++hi;
    }
    const double count = static_cast<double>(hi - lo);
    if (count < 3.0) continue;
    const double gyro_std =
        TotalStd(sums.gyro[hi] - sums.gyro[lo], sums.gyro_sq[hi] - sums.gyro_sq[lo], count);
    const double accel_std =
        TotalStd(sums.accel[hi] - sums.accel[lo], sums.accel_sq[hi] - sums.accel_sq[lo], count);
    const Eigen::Vector3d mean_gyro = (sums.gyro[hi] - sums.gyro[lo]) / count + sums.gyro_ref;
    is_static[k] = gyro_std < options.gyro_std_threshold_rad_s &&
                   accel_std < options.accel_std_threshold_m_s2 &&
                   mean_gyro.norm() < options.max_mean_gyro_rad_s;
  }

  std::size_t k = 0;
  while (k < n) {
    if (!is_static[k]) {
      ++k;
      continue;
    }
    std::size_t end = k + 1;
    while (end < n && is_static[end] && segment[end] == segment[k]) ++end;
    const double duration_s = imu[index[end - 1]].t_log_s - imu[index[k]].t_log_s;
    if (duration_s >= options.min_duration_s) {
      result.intervals.push_back(
          SummariseInterval(imu, index[k], index[end - 1] + 1, options.imu_instance));
    } else {
      ++result.short_intervals_dropped;
    }
    k = end;
  }
  return result;
}

}  // namespace boresight
