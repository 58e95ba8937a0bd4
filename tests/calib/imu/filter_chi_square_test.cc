// Chi-square quantiles of the innovation gate against tabulated values.
#include "calib/imu/filter_chi_square.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace boresight {
namespace {

TEST(FilterChiSquareTest, QuantilesMatchTables) {
  EXPECT_NEAR(ChiSquareQuantile(1, 0.95), 3.841458820694124, 1e-9);
  EXPECT_NEAR(ChiSquareQuantile(2, 0.95), 5.991464547107979, 1e-9);
  EXPECT_NEAR(ChiSquareQuantile(3, 0.95), 7.814727903251178, 1e-9);
  EXPECT_NEAR(ChiSquareQuantile(1, 0.9999), 15.13670566, 1e-6);
  EXPECT_NEAR(ChiSquareQuantile(3, 0.9999), 21.10751347, 1e-6);
}

TEST(FilterChiSquareTest, CdfAndQuantileAreInverse) {
  for (int dof = 1; dof <= 3; ++dof) {
    for (double p : {0.01, 0.5, 0.9, 0.999}) {
      EXPECT_NEAR(ChiSquareCdf(dof, ChiSquareQuantile(dof, p)), p, 1e-10);
    }
  }
}

TEST(FilterChiSquareTest, RejectsUnsupportedArguments) {
  EXPECT_THROW(ChiSquareQuantile(4, 0.9), std::invalid_argument);
  EXPECT_THROW(ChiSquareQuantile(1, 1.0), std::invalid_argument);
  EXPECT_THROW(ChiSquareCdf(2, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace boresight
