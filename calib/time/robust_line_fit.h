// Robust straight-line fit y = intercept + slope * (x - x_reference), unit-agnostic (the caller's
// names carry the units: intercept and scale in the unit of y, slope in y per x).
//
// Method: a Theil-Sen seed (median of pairwise slopes, taken between the medians of up to
// `seed_bins` consecutive groups of points sorted by x, so it stays O(bins^2) for long series),
// then iteratively reweighted least squares with Huber weights. The scale is robust,
// sigma = kSigmaPerMad * MAD of the whitened residuals r_i / sigma_i (floored at `min_scale`);
// points with |r_i / sigma_i| > rejection_sigma * sigma are rejected (weight 0) in each round and
// reported. Tolerates up to ~29 % wild points (the Theil-Sen breakdown point). The sigmas of
// intercept and slope scale the weighted normal equations by chi^2 / (inliers - parameters):
// without a priori sigmas that is the empirical residual variance; with them it is at least 1.
#pragma once

#include <span>
#include <vector>

namespace boresight {

struct RobustLineFitOptions {
  bool fit_slope = true;     // false: the slope is held at fixed_slope, only the intercept fits
  double fixed_slope = 0.0;  // the slope when fit_slope is false
  int seed_bins = 64;        // groups whose medians seed Theil-Sen (n <= 2 * bins: no grouping)
  double huber_knee_sigma = 1.5;  // Huber weight 1 inside the knee, knee / |z| outside (sigmas)
  double rejection_sigma = 5.0;   // |whitened residual| above this many robust sigmas: rejected
  double min_scale = 0.0;         // floor for the robust sigma of whitened residuals
  int max_iterations = 30;        // reweighting rounds
};

struct RobustLineFit {
  double x_reference = 0.0;      // the x at which `intercept` holds (the median x)
  double intercept = 0.0;        // y at x_reference
  double slope = 0.0;            // dy / dx
  double intercept_sigma = 0.0;  // 1-sigma, weighted normal equations x variance factor (below)
  double slope_sigma = 0.0;      // 1-sigma; 0 when the slope is fixed
  double scale = 0.0;            // robust sigma of the whitened residuals (kSigmaPerMad * MAD)
  std::vector<bool> inlier;      // per input point: not rejected in the final round
  int num_inliers = 0;
  int iterations = 0;
  bool converged = false;  // the last round moved the line by < 1e-9 robust sigmas
};

// Fits the line through (x[i], y[i]) with a priori 1-sigma `sigma[i]` (empty: all 1). Throws
// std::invalid_argument for mismatched sizes, no points, a non-finite value, a sigma <= 0, or
// (when fitting the slope) fewer than two distinct x; bad options throw too.
RobustLineFit FitRobustLine(std::span<const double> x, std::span<const double> y,
                            std::span<const double> sigma, const RobustLineFitOptions& options);

}  // namespace boresight
