#include "calib/stats/angle_statistics.h"

#include <utility>
#include <vector>

#include "calib/geometry/angles.h"
#include "calib/stats/summary_statistics.h"

namespace boresight {

AngleStatistics ComputeAngleStatistics(std::string label, std::span<const double> differences_deg) {
  CheckAllFinite(differences_deg, label);  // before wrapping, which turns an infinity into NaN
  std::vector<double> wrapped_deg;
  wrapped_deg.reserve(differences_deg.size());
  for (const double difference_deg : differences_deg) {
    wrapped_deg.push_back(WrapTo180Deg(difference_deg));
  }
  const SummaryStatistics summary = ComputeSummaryStatistics(wrapped_deg, label);
  AngleStatistics statistics;
  statistics.label = std::move(label);
  statistics.n = summary.n;
  statistics.mean_deg = summary.mean;
  statistics.std_deg = summary.std_dev;
  statistics.median_deg = summary.median;
  statistics.mad_deg = summary.mad;
  statistics.sigma_from_mad_deg = summary.sigma_from_mad;
  statistics.rms_deg = summary.rms;
  statistics.max_abs_deg = summary.max_abs;
  statistics.p95_abs_deg = summary.p95_abs;
  return statistics;
}

YawPitchRollDifferenceDeg WrappedDifferenceDeg(const YawPitchRoll& a, const YawPitchRoll& b) {
  return {WrapTo180Deg(DegFromRad(a.yaw_rad - b.yaw_rad)),
          WrapTo180Deg(DegFromRad(a.pitch_rad - b.pitch_rad)),
          WrapTo180Deg(DegFromRad(a.roll_rad - b.roll_rad))};
}

YawPitchRollStatistics ComputeYawPitchRollStatistics(
    const std::string& label, std::span<const YawPitchRollDifferenceDeg> differences) {
  std::vector<double> yaw_deg;
  std::vector<double> pitch_deg;
  std::vector<double> roll_deg;
  for (const YawPitchRollDifferenceDeg& difference : differences) {
    yaw_deg.push_back(difference.yaw_deg);
    pitch_deg.push_back(difference.pitch_deg);
    roll_deg.push_back(difference.roll_deg);
  }
  return {ComputeAngleStatistics(label + ": yaw", yaw_deg),
          ComputeAngleStatistics(label + ": pitch", pitch_deg),
          ComputeAngleStatistics(label + ": roll", roll_deg)};
}

}  // namespace boresight
