// Statistics of angle differences (the paper's std and MAD), in degrees at this output boundary.
//
// Every difference is wrapped to (-180, 180] deg (WrapTo180Deg of calib/geometry/angles.h)
// before any statistic, so 358 deg counts as -2 deg and -180 deg as +180 deg. The statistics are
// then the ordinary ones of the wrapped values (definitions in summary_statistics.h): the mean is
// the arithmetic mean of the wrapped values, not a circular mean, which suits differences that
// cluster around 0 (the use here) and misleads for differences that straddle +-180 deg.
//
// Each result carries a label saying what was compared to what, e.g.
// "APM after mounting vs photo: roll".
#pragma once

#include <limits>
#include <span>
#include <string>

#include "calib/geometry/rotation.h"

namespace boresight {

struct AngleStatistics {
  std::string label;                                             // what was compared to what
  int n = 0;                                                     // number of differences
  double mean_deg = std::numeric_limits<double>::quiet_NaN();    // arithmetic mean
  double std_deg = std::numeric_limits<double>::quiet_NaN();     // sample std (n - 1)
  double median_deg = std::numeric_limits<double>::quiet_NaN();  // 50th percentile
  double mad_deg = std::numeric_limits<double>::quiet_NaN();     // median(|x - median|)
  double sigma_from_mad_deg = std::numeric_limits<double>::quiet_NaN();  // 1.4826 * MAD
  double rms_deg = std::numeric_limits<double>::quiet_NaN();             // root mean square
  double max_abs_deg = std::numeric_limits<double>::quiet_NaN();         // largest |x|
  double p95_abs_deg = std::numeric_limits<double>::quiet_NaN();         // 95th percentile of |x|
};

// Statistics of angle differences in degrees, each wrapped to (-180, 180] first. Empty input
// gives n = 0 and NaN statistics; a non-finite difference throws std::invalid_argument naming
// the label, its index and its value.
AngleStatistics ComputeAngleStatistics(std::string label, std::span<const double> differences_deg);

// Per-axis difference a - b of two yaw/pitch/roll triples, in degrees, each wrapped to
// (-180, 180].
struct YawPitchRollDifferenceDeg {
  double yaw_deg = 0.0;
  double pitch_deg = 0.0;
  double roll_deg = 0.0;
};
YawPitchRollDifferenceDeg WrappedDifferenceDeg(const YawPitchRoll& a, const YawPitchRoll& b);

struct YawPitchRollStatistics {
  AngleStatistics yaw;    // label "<label>: yaw"
  AngleStatistics pitch;  // label "<label>: pitch"
  AngleStatistics roll;   // label "<label>: roll"
};
// ComputeAngleStatistics of each axis of the differences.
YawPitchRollStatistics ComputeYawPitchRollStatistics(
    const std::string& label, std::span<const YawPitchRollDifferenceDeg> differences);

}  // namespace boresight
