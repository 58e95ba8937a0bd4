#include "calib/time/robust_line_fit.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "calib/stats/summary_statistics.h"

namespace boresight {
namespace {

void CheckOptions(const RobustLineFitOptions& options) {
  if (!std::isfinite(options.fixed_slope)) {
    throw std::invalid_argument("robust line fit: fixed_slope is not finite");
  }
  if (options.seed_bins < 2) throw std::invalid_argument("robust line fit: seed_bins < 2");
  if (!(options.huber_knee_sigma > 0.0)) {
    throw std::invalid_argument("robust line fit: huber_knee_sigma must be > 0");
  }
  if (!(options.rejection_sigma > 0.0)) {
    throw std::invalid_argument("robust line fit: rejection_sigma must be > 0");
  }
  if (!(options.min_scale >= 0.0) || !std::isfinite(options.min_scale)) {
    throw std::invalid_argument("robust line fit: min_scale must be >= 0");
  }
  if (options.max_iterations < 1) {
    throw std::invalid_argument("robust line fit: max_iterations < 1");
  }
}

// Theil-Sen slope between the medians of consecutive groups of the points sorted by x.
double TheilSenSeedSlope(std::span<const double> x, std::span<const double> y, int bins) {
  std::vector<size_t> order(x.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return x[a] < x[b]; });
  const size_t n = x.size();
  const size_t groups = n <= 2 * static_cast<size_t>(bins) ? n : static_cast<size_t>(bins);
  std::vector<double> group_x, group_y;
  for (size_t g = 0; g < groups; ++g) {
    const size_t begin = g * n / groups;
    const size_t end = (g + 1) * n / groups;
    std::vector<double> gx, gy;
    for (size_t k = begin; k < end; ++k) {
      gx.push_back(x[order[k]]);
      gy.push_back(y[order[k]]);
    }
    group_x.push_back(Median(gx));
    group_y.push_back(Median(gy));
  }
  std::vector<double> slopes;
  for (size_t i = 0; i < groups; ++i) {
    for (size_t j = i + 1; j < groups; ++j) {
      const double dx = group_x[j] - group_x[i];
      if (dx > 0.0) slopes.push_back((group_y[j] - group_y[i]) / dx);
    }
  }
  if (slopes.empty()) throw std::invalid_argument("robust line fit: fewer than two distinct x");
  return Median(slopes);
}

}  // namespace

RobustLineFit FitRobustLine(std::span<const double> x, std::span<const double> y,
                            std::span<const double> sigma, const RobustLineFitOptions& options) {
  CheckOptions(options);
  const size_t n = x.size();
  if (n == 0) throw std::invalid_argument("robust line fit: no points");
  if (y.size() != n || (!sigma.empty() && sigma.size() != n)) {
    throw std::invalid_argument("robust line fit: x, y and sigma differ in length");
  }
  CheckAllFinite(x, "robust line fit: x");
  CheckAllFinite(y, "robust line fit: y");
  CheckAllFinite(sigma, "robust line fit: sigma");
  for (size_t i = 0; i < sigma.size(); ++i) {
    if (!(sigma[i] > 0.0)) {
      throw std::invalid_argument("robust line fit: sigma [" + std::to_string(i) + "] <= 0");
    }
  }
  auto sigma_of = [&](size_t i) { return sigma.empty() ? 1.0 : sigma[i]; };

  RobustLineFit fit;
  fit.x_reference = Median(x);
  fit.slope = options.fit_slope ? TheilSenSeedSlope(x, y, options.seed_bins) : options.fixed_slope;
  {
    std::vector<double> intercepts(n);
    for (size_t i = 0; i < n; ++i) intercepts[i] = y[i] - fit.slope * (x[i] - fit.x_reference);
    fit.intercept = Median(intercepts);
  }

  double span_x = 1.0;  // convergence is judged by the change of the line over the data
  double max_abs_z_data = 0.0;
  for (size_t i = 0; i < n; ++i) {
    span_x = std::max(span_x, std::abs(x[i] - fit.x_reference));
    max_abs_z_data = std::max(max_abs_z_data, std::abs(y[i] / sigma_of(i)));
  }
  // With a zero scale (exact data and min_scale 0) only round-off separates the inliers.
  const double zero_scale_threshold = 1e-9 * (1.0 + max_abs_z_data);

  std::vector<double> z(n), abs_dev(n), weight(n);
  double sum_w = 0.0, mean_x = 0.0, sxx = 0.0;
  // One round: robust scale, rejection and Huber weights of the current line, then the weighted
  // least-squares line (normal equations about the weighted mean x). Returns the line's change.
  auto round = [&]() {
    for (size_t i = 0; i < n; ++i) {
      z[i] = (y[i] - fit.intercept - fit.slope * (x[i] - fit.x_reference)) / sigma_of(i);
    }
    const double median_z = Median(z);
    for (size_t i = 0; i < n; ++i) abs_dev[i] = std::abs(z[i] - median_z);
    fit.scale = std::max(kSigmaPerMad * Median(abs_dev), options.min_scale);
    const double threshold =
        fit.scale > 0.0 ? options.rejection_sigma * fit.scale : zero_scale_threshold;
    const double knee = options.huber_knee_sigma * fit.scale;
    sum_w = 0.0;
    double sum_wx = 0.0, sum_wy = 0.0;
    fit.num_inliers = 0;
    for (size_t i = 0; i < n; ++i) {
      const double abs_z = std::abs(z[i]);
      fit.inlier[i] = abs_z <= threshold;
      const double huber = abs_z <= knee || abs_z == 0.0 ? 1.0 : knee / abs_z;
      weight[i] = fit.inlier[i] ? huber / (sigma_of(i) * sigma_of(i)) : 0.0;
      if (fit.inlier[i]) ++fit.num_inliers;
      sum_w += weight[i];
      sum_wx += weight[i] * x[i];
      sum_wy += weight[i] * y[i];
    }
    mean_x = sum_wx / sum_w;  // sum_w > 0: the point of median residual is always an inlier
    const double mean_y = sum_wy / sum_w;
    sxx = 0.0;
    double sxy = 0.0;
    for (size_t i = 0; i < n; ++i) {
      sxx += weight[i] * (x[i] - mean_x) * (x[i] - mean_x);
      sxy += weight[i] * (x[i] - mean_x) * (y[i] - mean_y);
    }
    const double new_slope = (options.fit_slope && sxx > 0.0) ? sxy / sxx : fit.slope;
    const double new_intercept = mean_y + new_slope * (fit.x_reference - mean_x);
    const double change =
        std::abs(new_intercept - fit.intercept) + std::abs(new_slope - fit.slope) * span_x;
    fit.slope = new_slope;
    fit.intercept = new_intercept;
    return change;
  };

  fit.inlier.assign(n, true);
  const double typical_sigma = sigma.empty() ? 1.0 : Median(sigma);
  for (fit.iterations = 1; fit.iterations <= options.max_iterations; ++fit.iterations) {
    const double change = round();
    if (change <= 1e-9 * fit.scale * typical_sigma || change == 0.0) {
      fit.converged = true;
      break;
    }
  }
  fit.iterations = std::min(fit.iterations, options.max_iterations);

  // Covariance from the final weights, scaled by the residual variance factor chi^2 / dof: the
  // empirical scatter without a priori sigmas; with them, only when the residuals scatter more
  // than the sigmas say.
  const int parameters = options.fit_slope ? 2 : 1;
  double chi_square = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double r = y[i] - fit.intercept - fit.slope * (x[i] - fit.x_reference);
    chi_square += weight[i] * r * r;
  }
  double variance_factor =
      fit.num_inliers > parameters ? chi_square / (fit.num_inliers - parameters) : 1.0;
  if (!sigma.empty()) variance_factor = std::max(variance_factor, 1.0);
  const bool slope_known = options.fit_slope && sxx > 0.0;
  const double dx_ref = fit.x_reference - mean_x;
  fit.slope_sigma = slope_known ? std::sqrt(variance_factor / sxx) : 0.0;
  fit.intercept_sigma =
      std::sqrt(variance_factor * (1.0 / sum_w + (slope_known ? dx_ref * dx_ref / sxx : 0.0)));
  return fit;
}

}  // namespace boresight
