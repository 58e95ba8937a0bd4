// The logger's clock against GPS time, fitted over every GNSS message of a log:
//   t_gps = t_gps_reference + (1 + drift_ppm * 1e-6) * (t_log_s - t_log_reference_s)
// with t_gps in ns since the GPS epoch (gps_time.h) and t_log_s the logger's monotonic clock in
// seconds (DataFlash TimeUS / 1e6). UTC follows through the leap-second table.
//
// Inputs are GnssSample pairs (t_log_s, gps_week + gps_tow_s). A message's t_log_s is normally
// when the logger received it, so it lags the fix's own GPS time by a latency that is never
// negative (serial transfer, parsing, scheduling): gps - log = offset - latency. With
// `GnssTimeTag::kArrival` the fit therefore maps to the lower envelope of the latency: the line
// is fitted robustly (Theil-Sen seed, Huber, MAD scale), then moved so that only
// `envelope_quantile` of the inliers arrive faster than it. The constant part of the latency that
// even the fastest message has cannot be seen in the log and stays in the mapping. With
// `kSampleTime` (t_log_s is the fix's own sample time, e.g. ArduPilot GPA.SMS) the central line
// is used as is.
//
// Bad samples are never dropped silently: samples without GPS time are counted, invalid times
// and outliers (wild values, week-rollover errors, late messages) are listed by input index.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "calib/imu/sensor_log.h"
#include "calib/stats/summary_statistics.h"

namespace boresight {

// What GnssSample::t_log_s means.
enum class GnssTimeTag {
  kArrival,     // when the logger received the message (one-sided latency): lower envelope
  kSampleTime,  // the fix's own sample time in the log clock (symmetric noise): central line
};

struct LogGpsFitOptions {
  GnssTimeTag time_tag = GnssTimeTag::kArrival;  // how to read t_log_s (see above)
  double envelope_quantile = 0.05;  // kArrival: share of inliers allowed faster than the envelope
  bool fit_drift = true;            // false: drift held at 0 (offset only)
  double min_span_for_drift_s = 60.0;  // shorter fitted spans: drift held at 0, with a warning
  double huber_knee_sigma = 1.5;       // Huber knee in robust sigmas
  double rejection_sigma = 5.0;        // |residual| above this many robust sigmas: rejected
  double min_scale_s = 2e-4;  // floor of the robust sigma (GPS times often have 1 ms steps)
  int min_gps_week = 1;       // earlier weeks count as "no GPS time" (loggers write 0 before lock)
};

// Throws std::invalid_argument naming the first bad field.
void CheckLogGpsFitOptions(const LogGpsFitOptions& options);

struct LogGpsFit {
  double t_log_reference_s = 0.0;       // log time at which t_gps_reference_ns holds (median)
  std::int64_t t_gps_reference_ns = 0;  // GPS time at t_log_reference_s (ns since GPS epoch)
  double drift_ppm = 0.0;               // d t_gps / d t_log - 1, in 1e-6; > 0: log clock slow
  bool drift_fitted = false;            // false: held at 0 (option, short span, one sample)
  double offset_sigma_s = 0.0;          // 1-sigma of the mapping at t_log_reference_s
  double drift_sigma_ppm = 0.0;         // 1-sigma of drift_ppm (0 when not fitted)
  double envelope_shift_s = 0.0;        // mapping minus central line (kArrival; 0 otherwise)
  double t_log_first_s = 0.0;           // fitted span: first used sample
  double t_log_last_s = 0.0;            // fitted span: last used sample
  int num_samples = 0;                  // GnssSamples given
  int num_without_gps_time = 0;         // gps_week < min_gps_week (not used, counted)
  std::vector<int> invalid_indices;     // t_log_s not finite or > 1e9 s; tow outside [0, 604800) s
  std::vector<int> rejected_indices;    // outliers of the robust fit
  int num_used = 0;                     // inliers that define the fit
  SummaryStatistics residual_s;         // inliers: (t_gps - central line) in seconds
  double latency_median_s = 0.0;        // kArrival: inliers' delay behind the envelope, median
  double latency_p95_s = 0.0;           // ... 95th percentile
  double latency_max_s = 0.0;           // ... largest
  std::vector<std::string> warnings;    // everything unusual, in words
};

// Fits the log clock to GPS time. Throws std::invalid_argument when no sample has a valid GPS
// time (naming the counts) or for bad options.
LogGpsFit FitLogToGps(std::span<const GnssSample> samples, const LogGpsFitOptions& options = {});

// GPS time (ns since the GPS epoch) of a log time, by the fitted mapping.
std::int64_t GpsNsFromLogS(const LogGpsFit& fit, double t_log_s);

// UTC (ns since 1970, POSIX) of a log time: GpsNsFromLogS through the leap-second table.
std::int64_t UtcNsFromLogS(const LogGpsFit& fit, double t_log_s);

// The log time of a GPS time (the inverse mapping).
double LogSFromGpsNs(const LogGpsFit& fit, std::int64_t t_gps_ns);

// UTC of each trigger event's t_log_s, in the events' order.
std::vector<std::int64_t> TriggerTimesUtcNs(const LogGpsFit& fit,
                                            std::span<const TriggerEvent> triggers);

}  // namespace boresight
