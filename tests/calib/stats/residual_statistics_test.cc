#include "calib/stats/residual_statistics.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace boresight {
namespace {

constexpr double kTolerance = 1e-12;

TEST(ResidualStatisticsTest, HandComputedExampleWithoutWrapping) {
  // x = 0.1, -0.2, 0.3, 358 m (no wrapping for lengths):
  //   mean = 358.2 / 4 = 89.55; median = (0.1 + 0.3) / 2 = 0.2;
  //   |x - 0.2| = 0.1, 0.4, 0.1, 357.8 -> sorted 0.1, 0.1, 0.4, 357.8 -> MAD = 0.25;
  //   rms = sqrt((0.01 + 0.04 + 0.09 + 128164) / 4); max |x| = 358;
  //   |x| sorted 0.1, 0.2, 0.3, 358: h = 2.85 -> 0.3 + 0.85 * 357.7 = 304.345.
  const std::vector<double> residuals_m = {0.1, -0.2, 0.3, 358.0};
  const ResidualStatistics statistics = ComputeResidualStatistics("check points: x", residuals_m);
  EXPECT_EQ(statistics.label, "check points: x");
  EXPECT_EQ(statistics.n, 4);
  EXPECT_NEAR(statistics.mean_m, 89.55, 1e-12);
  EXPECT_NEAR(statistics.median_m, 0.2, kTolerance);
  EXPECT_NEAR(statistics.mad_m, 0.25, kTolerance);
  EXPECT_NEAR(statistics.sigma_from_mad_m, 1.4826 * 0.25, kTolerance);
  EXPECT_NEAR(statistics.rms_m, std::sqrt(128164.14 / 4.0), 1e-10);
  EXPECT_EQ(statistics.max_abs_m, 358.0);
  EXPECT_NEAR(statistics.p95_abs_m, 304.345, 1e-10);
  // Sample std: deviations -89.45, -89.75, -89.25, 268.45;
  //   squares 8001.3025 + 8055.0625 + 7965.5625 + 72065.4025 = 96087.33, / 3 = 32029.11.
  EXPECT_NEAR(statistics.std_m, std::sqrt(32029.11), 1e-9);
}

TEST(ResidualStatisticsTest, EmptyAndNonFinite) {
  const ResidualStatistics empty = ComputeResidualStatistics("none", std::vector<double>{});
  EXPECT_EQ(empty.n, 0);
  EXPECT_TRUE(std::isnan(empty.mean_m));
  EXPECT_TRUE(std::isnan(empty.p95_abs_m));
  EXPECT_THROW(ComputeResidualStatistics(
                   "bad", std::vector<double>{std::numeric_limits<double>::quiet_NaN()}),
               std::invalid_argument);
}

}  // namespace
}  // namespace boresight
