#include "calib/time/log_gps_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "calib/time/gps_time.h"
#include "calib/time/robust_line_fit.h"

namespace boresight {
namespace {

void Require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("log -> GPS fit options: ") + what);
}

std::int64_t NsFromSeconds(double seconds) { return std::llround(seconds * 1e9); }

}  // namespace

void CheckLogGpsFitOptions(const LogGpsFitOptions& options) {
  Require(options.envelope_quantile >= 0.0 && options.envelope_quantile < 0.5,
          "envelope_quantile must be in [0, 0.5)");
  Require(options.min_span_for_drift_s >= 0.0 && std::isfinite(options.min_span_for_drift_s),
          "min_span_for_drift_s must be >= 0");
  Require(options.huber_knee_sigma > 0.0, "huber_knee_sigma must be > 0");
  Require(options.rejection_sigma > 0.0, "rejection_sigma must be > 0");
  Require(options.min_scale_s > 0.0 && std::isfinite(options.min_scale_s),
          "min_scale_s must be > 0");
  Require(options.min_gps_week >= 0, "min_gps_week must be >= 0");
}

LogGpsFit FitLogToGps(std::span<const GnssSample> samples, const LogGpsFitOptions& options) {
  CheckLogGpsFitOptions(options);
  LogGpsFit fit;
  fit.num_samples = static_cast<int>(samples.size());

  // Samples with a usable GPS time, as (t_log_s, gps - log in ns).
  std::vector<int> used_index;
  std::vector<double> t_log_s;
  std::vector<std::int64_t> gps_minus_log_ns;
  for (size_t i = 0; i < samples.size(); ++i) {
    const GnssSample& sample = samples[i];
    if (sample.gps_week < options.min_gps_week) {
      ++fit.num_without_gps_time;
      continue;
    }
    if (!std::isfinite(sample.t_log_s) || std::abs(sample.t_log_s) > 1e9 ||
        !IsValidGpsWeekTow(sample.gps_week, sample.gps_tow_s)) {
      fit.invalid_indices.push_back(static_cast<int>(i));
      continue;
    }
    used_index.push_back(static_cast<int>(i));
    t_log_s.push_back(sample.t_log_s);
    gps_minus_log_ns.push_back(GpsNsFromWeekTow(sample.gps_week, sample.gps_tow_s) -
                               NsFromSeconds(sample.t_log_s));
  }
  if (!fit.invalid_indices.empty()) {
    std::ostringstream text;
    text << fit.invalid_indices.size() << " GNSS samples with an invalid time (first: sample "
         << fit.invalid_indices.front() << ")";
    fit.warnings.push_back(text.str());
  }
  if (fit.num_without_gps_time > 0) {
    fit.warnings.push_back(std::to_string(fit.num_without_gps_time) +
                           " GNSS samples without GPS time (week < " +
                           std::to_string(options.min_gps_week) + ")");
  }
  if (used_index.empty()) {
    std::ostringstream text;
    text << "log -> GPS fit: no GNSS sample with a valid GPS time (" << samples.size()
         << " samples, " << fit.num_without_gps_time << " without GPS time, "
         << fit.invalid_indices.size() << " invalid)";
    throw std::invalid_argument(text.str());
  }

  // Work in seconds about the median offset so that doubles keep sub-microsecond precision
  // (and a week-rollover error is just a huge residual).
  std::vector<std::int64_t> sorted_offsets = gps_minus_log_ns;
  std::nth_element(sorted_offsets.begin(), sorted_offsets.begin() + sorted_offsets.size() / 2,
                   sorted_offsets.end());
  const std::int64_t base_ns = sorted_offsets[sorted_offsets.size() / 2];
  std::vector<double> y_s(used_index.size());
  for (size_t k = 0; k < used_index.size(); ++k) {
    y_s[k] = static_cast<double>(gps_minus_log_ns[k] - base_ns) * 1e-9;
  }
  const auto [min_it, max_it] = std::minmax_element(t_log_s.begin(), t_log_s.end());
  const double span_s = *max_it - *min_it;
  const bool want_drift = options.fit_drift && used_index.size() >= 3;
  const bool span_allows_drift = span_s >= options.min_span_for_drift_s;
  if (want_drift && !span_allows_drift) {
    std::ostringstream text;
    text << "drift held at 0: the GNSS times span " << span_s << " s < "
         << options.min_span_for_drift_s << " s";
    fit.warnings.push_back(text.str());
  }

  RobustLineFitOptions line_options;
  line_options.fit_slope = want_drift && span_allows_drift;
  line_options.huber_knee_sigma = options.huber_knee_sigma;
  line_options.rejection_sigma = options.rejection_sigma;
  line_options.min_scale = options.min_scale_s;
  const RobustLineFit line = FitRobustLine(t_log_s, y_s, {}, line_options);

  fit.drift_fitted = line_options.fit_slope;
  fit.drift_ppm = line.slope * 1e6;
  fit.drift_sigma_ppm = line.slope_sigma * 1e6;
  fit.offset_sigma_s = line.intercept_sigma;
  fit.t_log_reference_s = line.x_reference;

  std::vector<double> residual_s;
  fit.t_log_first_s = std::numeric_limits<double>::infinity();
  fit.t_log_last_s = -std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < used_index.size(); ++k) {
    if (!line.inlier[k]) {
      fit.rejected_indices.push_back(used_index[k]);
      continue;
    }
    residual_s.push_back(y_s[k] - line.intercept - line.slope * (t_log_s[k] - line.x_reference));
    fit.t_log_first_s = std::min(fit.t_log_first_s, t_log_s[k]);
    fit.t_log_last_s = std::max(fit.t_log_last_s, t_log_s[k]);
  }
  fit.num_used = static_cast<int>(residual_s.size());
  fit.residual_s = ComputeSummaryStatistics(residual_s, "log -> GPS residuals");
  if (!fit.rejected_indices.empty()) {
    std::ostringstream text;
    text << fit.rejected_indices.size() << " GNSS samples rejected as outliers of the log -> GPS "
         << "fit (first: sample " << fit.rejected_indices.front() << ")";
    fit.warnings.push_back(text.str());
  }

  // gps - log = offset - latency: the envelope is the line that only envelope_quantile of the
  // inliers lie above; latencies are measured down from it.
  if (options.time_tag == GnssTimeTag::kArrival) {
    fit.envelope_shift_s = PercentileLinear(residual_s, 100.0 * (1.0 - options.envelope_quantile));
    std::vector<double> latency_s(residual_s.size());
    for (size_t k = 0; k < residual_s.size(); ++k) {
      latency_s[k] = fit.envelope_shift_s - residual_s[k];
    }
    fit.latency_median_s = Median(latency_s);
    fit.latency_p95_s = PercentileLinear(latency_s, 95.0);
    fit.latency_max_s = *std::max_element(latency_s.begin(), latency_s.end());
  }

  fit.t_gps_reference_ns = base_ns + NsFromSeconds(fit.t_log_reference_s) +
                           NsFromSeconds(line.intercept + fit.envelope_shift_s);
  if (fit.t_gps_reference_ns < 0) {
    throw std::invalid_argument("log -> GPS fit: the fitted GPS time is before the GPS epoch");
  }
  return fit;
}

std::int64_t GpsNsFromLogS(const LogGpsFit& fit, double t_log_s) {
  if (!std::isfinite(t_log_s)) throw std::invalid_argument("GpsNsFromLogS: t_log_s is not finite");
  const double dt_log_s = t_log_s - fit.t_log_reference_s;
  return fit.t_gps_reference_ns + NsFromSeconds(dt_log_s * (1.0 + fit.drift_ppm * 1e-6));
}

std::int64_t UtcNsFromLogS(const LogGpsFit& fit, double t_log_s) {
  return UtcNsFromGpsNs(GpsNsFromLogS(fit, t_log_s));
}

double LogSFromGpsNs(const LogGpsFit& fit, std::int64_t t_gps_ns) {
  const double dt_gps_s = static_cast<double>(t_gps_ns - fit.t_gps_reference_ns) * 1e-9;
  return fit.t_log_reference_s + dt_gps_s / (1.0 + fit.drift_ppm * 1e-6);
}

std::vector<std::int64_t> TriggerTimesUtcNs(const LogGpsFit& fit,
                                            std::span<const TriggerEvent> triggers) {
  std::vector<std::int64_t> t_utc_ns;
  t_utc_ns.reserve(triggers.size());
  for (const TriggerEvent& trigger : triggers)
    t_utc_ns.push_back(UtcNsFromLogS(fit, trigger.t_log_s));
  return t_utc_ns;
}

}  // namespace boresight
