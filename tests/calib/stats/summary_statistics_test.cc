#include "calib/stats/summary_statistics.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace boresight {
namespace {

constexpr double kTolerance = 1e-12;

TEST(PercentileLinearTest, InterpolatesBetweenClosestRanks) {
  // Sorted 1, 2, 3, 4 (n = 4), h = 3 * percent / 100:
  //   P0 = 1; P50: h = 1.5 -> 2 + 0.5 * (3 - 2) = 2.5; P95: h = 2.85 -> 3 + 0.85 * 1 = 3.85;
  //   P100 = 4; P25: h = 0.75 -> 1.75.
  const std::vector<double> values = {3.0, 1.0, 4.0, 2.0};  // order does not matter
  EXPECT_NEAR(PercentileLinear(values, 0.0), 1.0, kTolerance);
  EXPECT_NEAR(PercentileLinear(values, 25.0), 1.75, kTolerance);
  EXPECT_NEAR(PercentileLinear(values, 50.0), 2.5, kTolerance);
  EXPECT_NEAR(PercentileLinear(values, 95.0), 3.85, kTolerance);
  EXPECT_NEAR(PercentileLinear(values, 100.0), 4.0, kTolerance);
  EXPECT_NEAR(Median(values), 2.5, kTolerance);
  // Odd count: the median is the middle value.
  EXPECT_EQ(Median(std::vector<double>{5.0, -1.0, 2.0}), 2.0);
  EXPECT_EQ(PercentileLinear(std::vector<double>{7.0}, 95.0), 7.0);
  EXPECT_TRUE(std::isnan(Median(std::vector<double>{})));
}

TEST(PercentileLinearTest, RejectsBadInput) {
  const std::vector<double> values = {1.0, 2.0};
  EXPECT_THROW(PercentileLinear(values, -1.0), std::invalid_argument);
  EXPECT_THROW(PercentileLinear(values, 100.5), std::invalid_argument);
  EXPECT_THROW(PercentileLinear(values, std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
  EXPECT_THROW(Median(std::vector<double>{1.0, std::numeric_limits<double>::infinity()}),
               std::invalid_argument);
}

TEST(SummaryStatisticsTest, HandComputedExample) {
  // x = 1, 2, 3, 4, 10 (n = 5)
  //   mean = 20 / 5 = 4
  //   deviations -3, -2, -1, 0, 6; squares 9 + 4 + 1 + 0 + 36 = 50; std = sqrt(50 / 4) = sqrt(12.5)
  //   median = 3; |x - 3| = 2, 1, 0, 1, 7 -> sorted 0, 1, 1, 2, 7 -> MAD = 1, sigma = 1.4826
  //   rms = sqrt((1 + 4 + 9 + 16 + 100) / 5) = sqrt(26); max |x| = 10
  //   p95 of |x|: h = 4 * 0.95 = 3.8 -> 4 + 0.8 * (10 - 4) = 8.8
  const std::vector<double> values = {1.0, 2.0, 3.0, 4.0, 10.0};
  const SummaryStatistics statistics = ComputeSummaryStatistics(values);
  EXPECT_EQ(statistics.n, 5);
  EXPECT_NEAR(statistics.mean, 4.0, kTolerance);
  EXPECT_NEAR(statistics.std_dev, std::sqrt(12.5), kTolerance);
  EXPECT_NEAR(statistics.median, 3.0, kTolerance);
  EXPECT_NEAR(statistics.mad, 1.0, kTolerance);
  EXPECT_NEAR(statistics.sigma_from_mad, 1.4826, kTolerance);
  EXPECT_NEAR(statistics.rms, std::sqrt(26.0), kTolerance);
  EXPECT_NEAR(statistics.max_abs, 10.0, kTolerance);
  EXPECT_NEAR(statistics.p95_abs, 8.8, kTolerance);
}

TEST(SummaryStatisticsTest, NegativeValuesUseAbsoluteValues) {
  // x = -10, 1, 2, 3: mean = -4 / 4 = -1; deviations -9, 2, 3, 4 -> 81 + 4 + 9 + 16 = 110,
  //   std = sqrt(110 / 3); median = (1 + 2) / 2 = 1.5; |x - 1.5| = 11.5, 0.5, 0.5, 1.5 ->
  //   MAD = (0.5 + 1.5) / 2 = 1; rms = sqrt((100 + 1 + 4 + 9) / 4) = sqrt(28.5); max |x| = 10;
  //   |x| sorted 1, 2, 3, 10: h = 3 * 0.95 = 2.85 -> 3 + 0.85 * 7 = 8.95.
  const std::vector<double> values = {-10.0, 1.0, 2.0, 3.0};
  const SummaryStatistics statistics = ComputeSummaryStatistics(values);
  EXPECT_NEAR(statistics.mean, -1.0, kTolerance);
  EXPECT_NEAR(statistics.std_dev, std::sqrt(110.0 / 3.0), kTolerance);
  EXPECT_NEAR(statistics.median, 1.5, kTolerance);
  EXPECT_NEAR(statistics.mad, 1.0, kTolerance);
  EXPECT_NEAR(statistics.rms, std::sqrt(28.5), kTolerance);
  EXPECT_NEAR(statistics.max_abs, 10.0, kTolerance);
  EXPECT_NEAR(statistics.p95_abs, 8.95, kTolerance);
}

TEST(SummaryStatisticsTest, EmptyAndSingleValue) {
  const SummaryStatistics empty = ComputeSummaryStatistics(std::vector<double>{});
  EXPECT_EQ(empty.n, 0);
  for (const double value : {empty.mean, empty.std_dev, empty.median, empty.mad,
                             empty.sigma_from_mad, empty.rms, empty.max_abs, empty.p95_abs}) {
    EXPECT_TRUE(std::isnan(value));
  }
  const SummaryStatistics single = ComputeSummaryStatistics(std::vector<double>{-3.0});
  EXPECT_EQ(single.n, 1);
  EXPECT_EQ(single.mean, -3.0);
  EXPECT_TRUE(std::isnan(single.std_dev));
  EXPECT_EQ(single.median, -3.0);
  EXPECT_EQ(single.mad, 0.0);
  EXPECT_EQ(single.sigma_from_mad, 0.0);
  EXPECT_EQ(single.rms, 3.0);
  EXPECT_EQ(single.max_abs, 3.0);
  EXPECT_EQ(single.p95_abs, 3.0);
}

TEST(SummaryStatisticsTest, StdHasNoCancellationForLargeOffsets) {
  // 1e9 + (-1, 0, 1): the deviations are exact, std = sqrt(2 / 2) = 1.
  const std::vector<double> values = {1e9 - 1.0, 1e9, 1e9 + 1.0};
  EXPECT_NEAR(ComputeSummaryStatistics(values).std_dev, 1.0, 1e-9);
}

TEST(SummaryStatisticsTest, NonFiniteValueThrowsWithIndex) {
  const std::vector<double> values = {1.0, 2.0, std::numeric_limits<double>::quiet_NaN()};
  try {
    ComputeSummaryStatistics(values, "check points");
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()), "check points: value [2] = nan is not finite");
  }
}

}  // namespace
}  // namespace boresight
