#include "calib/time/robust_line_fit.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace boresight {
namespace {

TEST(RobustLineFitTest, ExactLineWithWildPointsIsRecovered) {
  // y = 3 + 0.5 x on x = 0..99, with every fifth point (20 %) thrown off by +-1000.
  std::vector<double> x, y;
  for (int i = 0; i < 100; ++i) {
    x.push_back(i);
    y.push_back(3.0 + 0.5 * i + (i % 5 == 2 ? (i % 2 == 0 ? 1000.0 : -1000.0) : 0.0));
  }
  const RobustLineFit fit = FitRobustLine(x, y, {}, RobustLineFitOptions{});
  EXPECT_TRUE(fit.converged);
  EXPECT_NEAR(fit.slope, 0.5, 1e-12);
  EXPECT_NEAR(fit.intercept + fit.slope * (0.0 - fit.x_reference), 3.0, 1e-9);
  EXPECT_EQ(fit.num_inliers, 80);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(fit.inlier[i], i % 5 != 2) << i;
}

TEST(RobustLineFitTest, NoisyLineAgreesWithItsSigmas) {
  // Gaussian noise 0.1 plus 5 % gross errors; the estimate must lie within 4 sigma of the truth
  // and the sigmas must match the textbook value sigma / sqrt(sum (x - mean)^2).
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<double> x, y;
  for (int i = 0; i < 2000; ++i) {
    const double xi = 0.25 * i;
    x.push_back(xi);
    y.push_back(-2.0 + 0.01 * xi + noise(rng) + (i % 20 == 0 ? 50.0 : 0.0));
  }
  const RobustLineFit fit = FitRobustLine(x, y, {}, RobustLineFitOptions{});
  EXPECT_NEAR(fit.slope, 0.01, 4.0 * fit.slope_sigma);
  EXPECT_NEAR(fit.intercept, -2.0 + 0.01 * fit.x_reference, 4.0 * fit.intercept_sigma);
  const double sxx = 1900.0 * (std::pow(0.25 * 1999, 2) / 12.0);  // n * range^2 / 12, 1900 inliers
  EXPECT_NEAR(fit.slope_sigma, 0.1 / std::sqrt(sxx), 0.15 * 0.1 / std::sqrt(sxx));
  EXPECT_NEAR(fit.scale, 0.1, 0.01);
  EXPECT_EQ(fit.num_inliers, 1900);
}

TEST(RobustLineFitTest, SigmasWeightThePoints) {
  // Two groups on the same x: y = 1 with sigma 0.1 and y = 2 with sigma 1 (equal counts). The
  // weighted intercept is (100 * 1 + 1 * 2) / 101 with the slope fixed at 0.
  std::vector<double> x, y, sigma;
  for (int i = 0; i < 10; ++i) {
    x.push_back(i);
    y.push_back(1.0);
    sigma.push_back(0.1);
    x.push_back(i);
    y.push_back(2.0);
    sigma.push_back(1.0);
  }
  RobustLineFitOptions options;
  options.fit_slope = false;
  options.rejection_sigma = 1e6;
  options.huber_knee_sigma = 1e6;  // plain weighted least squares
  const RobustLineFit fit = FitRobustLine(x, y, sigma, options);
  EXPECT_NEAR(fit.intercept, 102.0 / 101.0, 1e-12);
  EXPECT_EQ(fit.slope, 0.0);
  EXPECT_EQ(fit.slope_sigma, 0.0);
}

TEST(RobustLineFitTest, RejectsBadInput) {
  const std::vector<double> x = {0.0, 1.0, 2.0};
  const std::vector<double> y = {0.0, 1.0, 2.0};
  const RobustLineFitOptions options;
  EXPECT_THROW(FitRobustLine({}, {}, {}, options), std::invalid_argument);
  EXPECT_THROW(FitRobustLine(x, std::vector<double>{0.0, 1.0}, {}, options), std::invalid_argument);
  EXPECT_THROW(FitRobustLine(x, std::vector<double>{0.0, std::nan(""), 2.0}, {}, options),
               std::invalid_argument);
  EXPECT_THROW(FitRobustLine(x, y, std::vector<double>{1.0, 0.0, 1.0}, options),
               std::invalid_argument);
  EXPECT_THROW(
      FitRobustLine(std::vector<double>{1.0, 1.0}, std::vector<double>{0.0, 1.0}, {}, options),
      std::invalid_argument);  // no two distinct x for the slope
  RobustLineFitOptions bad = options;
  bad.rejection_sigma = 0.0;
  EXPECT_THROW(FitRobustLine(x, y, {}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace boresight
