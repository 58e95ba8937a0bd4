#include "calib/stats/angle_statistics.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "calib/geometry/angles.h"

namespace boresight {
namespace {

constexpr double kTolerance = 1e-12;

TEST(AngleStatisticsTest, HandComputedExampleKeepsTheLabel) {
  // The same numbers as the summary example: x = 1, 2, 3, 4, 10 deg (nothing to wrap).
  //   mean 4, std sqrt(12.5), median 3, MAD 1, sigma 1.4826, rms sqrt(26), max 10, p95 8.8.
  const std::vector<double> differences_deg = {1.0, 2.0, 3.0, 4.0, 10.0};
  const AngleStatistics statistics =
      ComputeAngleStatistics("APM after mounting vs photo: roll", differences_deg);
  EXPECT_EQ(statistics.label, "APM after mounting vs photo: roll");
  EXPECT_EQ(statistics.n, 5);
  EXPECT_NEAR(statistics.mean_deg, 4.0, kTolerance);
  EXPECT_NEAR(statistics.std_deg, std::sqrt(12.5), kTolerance);
  EXPECT_NEAR(statistics.median_deg, 3.0, kTolerance);
  EXPECT_NEAR(statistics.mad_deg, 1.0, kTolerance);
  EXPECT_NEAR(statistics.sigma_from_mad_deg, 1.4826, kTolerance);
  EXPECT_NEAR(statistics.rms_deg, std::sqrt(26.0), kTolerance);
  EXPECT_NEAR(statistics.max_abs_deg, 10.0, kTolerance);
  EXPECT_NEAR(statistics.p95_abs_deg, 8.8, kTolerance);
}

TEST(AngleStatisticsTest, WrapsBeforeAnyStatistic) {
  // Raw differences 358, -358, 362, -2 wrap to -2, 2, 2, -2 (179 - (-179) = 358 is -2, not 358).
  //   mean 0; squares 4 * 4 = 16, std = sqrt(16 / 3); sorted -2, -2, 2, 2 -> median 0;
  //   |x - 0| = 2 each -> MAD 2; rms 2; max 2; p95 2.
  const std::vector<double> differences_deg = {358.0, -358.0, 362.0, -2.0};
  const AngleStatistics statistics = ComputeAngleStatistics("wrap", differences_deg);
  EXPECT_EQ(statistics.n, 4);
  EXPECT_NEAR(statistics.mean_deg, 0.0, kTolerance);
  EXPECT_NEAR(statistics.std_deg, std::sqrt(16.0 / 3.0), kTolerance);
  EXPECT_NEAR(statistics.median_deg, 0.0, kTolerance);
  EXPECT_NEAR(statistics.mad_deg, 2.0, kTolerance);
  EXPECT_NEAR(statistics.rms_deg, 2.0, kTolerance);
  EXPECT_NEAR(statistics.max_abs_deg, 2.0, kTolerance);
  EXPECT_NEAR(statistics.p95_abs_deg, 2.0, kTolerance);
}

TEST(AngleStatisticsTest, PlusMinus180Edge) {
  // -180 and 540 both wrap to +180 (the range is (-180, 180]): all three are the same angle.
  const std::vector<double> same_deg = {180.0, -180.0, 540.0};
  const AngleStatistics same = ComputeAngleStatistics("edge", same_deg);
  EXPECT_EQ(same.mean_deg, 180.0);
  EXPECT_EQ(same.std_deg, 0.0);
  EXPECT_EQ(same.median_deg, 180.0);
  EXPECT_EQ(same.mad_deg, 0.0);
  EXPECT_EQ(same.rms_deg, 180.0);
  EXPECT_EQ(same.max_abs_deg, 180.0);
  // Just inside the edge nothing moves: 180 and -179.5 stay apart, and the mean is the
  // arithmetic one of the wrapped values, (180 - 179.5) / 2 = 0.25 (documented: not circular).
  const std::vector<double> straddling_deg = {180.0, -179.5};
  const AngleStatistics straddling = ComputeAngleStatistics("straddling", straddling_deg);
  EXPECT_NEAR(straddling.mean_deg, 0.25, kTolerance);
  EXPECT_NEAR(straddling.max_abs_deg, 180.0, kTolerance);
}

TEST(AngleStatisticsTest, OutlierMovesTheStdButNotTheMad) {
  // Clean: -2, -1, 0, 1, 2 -> mean 0, std = sqrt(10 / 4), median 0, |x| = 2, 1, 0, 1, 2 -> MAD 1.
  // With the 2 replaced by an outlier of 90:
  //   mean = 88 / 5 = 17.6; deviations -19.6, -18.6, -17.6, -16.6, 72.4;
  //   squares 384.16 + 345.96 + 309.76 + 275.56 + 5241.76 = 6557.2; std = sqrt(6557.2 / 4) =
  //   sqrt(1639.3) = 40.49; median still 0; |x| sorted 0, 1, 1, 2, 90 -> MAD still 1.
  const std::vector<double> clean_deg = {-2.0, -1.0, 0.0, 1.0, 2.0};
  const std::vector<double> outlier_deg = {-2.0, -1.0, 0.0, 1.0, 90.0};
  const AngleStatistics clean = ComputeAngleStatistics("clean", clean_deg);
  const AngleStatistics outlier = ComputeAngleStatistics("outlier", outlier_deg);
  EXPECT_NEAR(clean.std_deg, std::sqrt(2.5), kTolerance);
  EXPECT_NEAR(outlier.std_deg, std::sqrt(1639.3), 1e-10);
  EXPECT_NEAR(outlier.mean_deg, 17.6, kTolerance);
  EXPECT_EQ(clean.median_deg, 0.0);
  EXPECT_EQ(outlier.median_deg, 0.0);
  EXPECT_EQ(clean.mad_deg, 1.0);
  EXPECT_EQ(outlier.mad_deg, 1.0);
  EXPECT_EQ(outlier.sigma_from_mad_deg, 1.4826);
  // rms = sqrt((4 + 1 + 0 + 1 + 8100) / 5) = sqrt(1621.2); p95: h = 3.8 -> 2 + 0.8 * 88 = 72.4.
  EXPECT_NEAR(outlier.rms_deg, std::sqrt(1621.2), 1e-10);
  EXPECT_NEAR(outlier.p95_abs_deg, 72.4, 1e-10);
}

TEST(AngleStatisticsTest, EmptyAndSingleDifference) {
  const AngleStatistics empty = ComputeAngleStatistics("none", std::vector<double>{});
  EXPECT_EQ(empty.label, "none");
  EXPECT_EQ(empty.n, 0);
  for (const double value :
       {empty.mean_deg, empty.std_deg, empty.median_deg, empty.mad_deg, empty.sigma_from_mad_deg,
        empty.rms_deg, empty.max_abs_deg, empty.p95_abs_deg}) {
    EXPECT_TRUE(std::isnan(value));
  }
  // One difference of 359 deg is -1 deg.
  const AngleStatistics single = ComputeAngleStatistics("one", std::vector<double>{359.0});
  EXPECT_EQ(single.n, 1);
  EXPECT_NEAR(single.mean_deg, -1.0, kTolerance);
  EXPECT_TRUE(std::isnan(single.std_deg));
  EXPECT_NEAR(single.median_deg, -1.0, kTolerance);
  EXPECT_EQ(single.mad_deg, 0.0);
  EXPECT_NEAR(single.rms_deg, 1.0, kTolerance);
}

TEST(AngleStatisticsTest, NonFiniteDifferenceThrowsNamingLabelAndValue) {
  const std::vector<double> differences_deg = {1.0, std::numeric_limits<double>::infinity()};
  try {
    ComputeAngleStatistics("Solmeta vs photo: yaw", differences_deg);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()), "Solmeta vs photo: yaw: value [1] = inf is not finite");
  }
}

TEST(WrappedDifferenceDegTest, PerAxisDifferencesAreWrapped) {
  // a - b: yaw 179 - (-179) = 358 -> -2; pitch 10 - 12 = -2; roll -179.5 - 179.5 = -359 -> 1.
  const YawPitchRoll a{RadFromDeg(179.0), RadFromDeg(10.0), RadFromDeg(-179.5)};
  const YawPitchRoll b{RadFromDeg(-179.0), RadFromDeg(12.0), RadFromDeg(179.5)};
  const YawPitchRollDifferenceDeg difference = WrappedDifferenceDeg(a, b);
  EXPECT_NEAR(difference.yaw_deg, -2.0, 1e-12);
  EXPECT_NEAR(difference.pitch_deg, -2.0, 1e-12);
  EXPECT_NEAR(difference.roll_deg, 1.0, 1e-12);
  // Yaw 1 deg against 359 deg (the output range [0, 360)) is +2 deg.
  EXPECT_NEAR(
      WrappedDifferenceDeg({RadFromDeg(1.0), 0.0, 0.0}, {RadFromDeg(359.0), 0.0, 0.0}).yaw_deg, 2.0,
      1e-12);
}

TEST(YawPitchRollStatisticsTest, OneStatisticPerAxisWithLabels) {
  // yaw: -2, 2 -> mean 0, rms 2; pitch: 1, 3 -> mean 2, std sqrt(2); roll: 0.5, 0.5 -> std 0.
  const std::vector<YawPitchRollDifferenceDeg> differences = {{-2.0, 1.0, 0.5}, {2.0, 3.0, 0.5}};
  const YawPitchRollStatistics statistics =
      ComputeYawPitchRollStatistics("APM vs photo", differences);
  EXPECT_EQ(statistics.yaw.label, "APM vs photo: yaw");
  EXPECT_EQ(statistics.pitch.label, "APM vs photo: pitch");
  EXPECT_EQ(statistics.roll.label, "APM vs photo: roll");
  EXPECT_EQ(statistics.yaw.n, 2);
  EXPECT_NEAR(statistics.yaw.mean_deg, 0.0, kTolerance);
  EXPECT_NEAR(statistics.yaw.rms_deg, 2.0, kTolerance);
  EXPECT_NEAR(statistics.pitch.mean_deg, 2.0, kTolerance);
  EXPECT_NEAR(statistics.pitch.std_deg, std::sqrt(2.0), kTolerance);
  EXPECT_NEAR(statistics.roll.std_deg, 0.0, kTolerance);
  EXPECT_NEAR(statistics.roll.median_deg, 0.5, kTolerance);
}

}  // namespace
}  // namespace boresight
