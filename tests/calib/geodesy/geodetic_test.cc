#include "calib/geodesy/geodetic.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "calib/geometry/angles.h"
#include "calib/geometry/rotation.h"
#include "reference_lines.h"

namespace boresight {
namespace {

using testing::ReadReferenceLines;

using testing::kToleranceDeg;
using testing::kToleranceM;
using testing::kWgs84AM;
using testing::kWgs84BM;

TEST(GeodeticTest, EcefMatchesCartConvert) {
  const auto lines = ReadReferenceLines("cartconvert_reference.txt", "ecef_from_geodetic", 6);
  ASSERT_GE(lines.size(), 10u);
  for (const auto& line : lines) {
    SCOPED_TRACE("cartconvert_reference.txt:" + std::to_string(line.line_number));
    const Eigen::Vector3d point_in_ecef_m =
        EcefFromGeodetic({line.Number(0), line.Number(1), line.Number(2)});
    EXPECT_NEAR(point_in_ecef_m.x(), line.Number(3), kToleranceM);
    EXPECT_NEAR(point_in_ecef_m.y(), line.Number(4), kToleranceM);
    EXPECT_NEAR(point_in_ecef_m.z(), line.Number(5), kToleranceM);
  }
}

TEST(GeodeticTest, GeodeticMatchesCartConvertReverse) {
  const auto lines = ReadReferenceLines("cartconvert_reference.txt", "geodetic_from_ecef", 6);
  ASSERT_GE(lines.size(), 5u);
  for (const auto& line : lines) {
    SCOPED_TRACE("cartconvert_reference.txt:" + std::to_string(line.line_number));
    const Geodetic point = GeodeticFromEcef({line.Number(0), line.Number(1), line.Number(2)});
    EXPECT_NEAR(point.lat_deg, line.Number(3), kToleranceDeg);
    EXPECT_NEAR(point.lon_deg, line.Number(4), kToleranceDeg);
    EXPECT_NEAR(point.h_ellipsoid_m, line.Number(5), kToleranceM);
  }
}

TEST(GeodeticTest, ForwardReferencePointsInvert) {
  // The ECEF values CartConvert printed lead back to its geodetic input (the longitude only off
  // the rotation axis, where it is undefined).
  const auto lines = ReadReferenceLines("cartconvert_reference.txt", "ecef_from_geodetic", 6);
  ASSERT_GE(lines.size(), 10u);
  for (const auto& line : lines) {
    SCOPED_TRACE("cartconvert_reference.txt:" + std::to_string(line.line_number));
    const Geodetic point = GeodeticFromEcef({line.Number(3), line.Number(4), line.Number(5)});
    EXPECT_NEAR(point.lat_deg, line.Number(0), kToleranceDeg);
    if (std::abs(line.Number(0)) < 90.0) {
      EXPECT_NEAR(WrapTo180Deg(point.lon_deg - line.Number(1)), 0.0, kToleranceDeg);
    }
    EXPECT_NEAR(point.h_ellipsoid_m, line.Number(2), kToleranceM);
  }
}

TEST(GeodeticTest, KnownAxisPoints) {
  // Equator at Greenwich: (a, 0, 0). North pole: (0, 0, b). 90 deg east, h = 100: (0, a + 100, 0).
  EXPECT_NEAR((EcefFromGeodetic({0.0, 0.0, 0.0}) - Eigen::Vector3d(kWgs84AM, 0, 0)).norm(), 0.0,
              kToleranceM);
  EXPECT_NEAR((EcefFromGeodetic({90.0, 0.0, 0.0}) - Eigen::Vector3d(0, 0, kWgs84BM)).norm(), 0.0,
              kToleranceM);
  EXPECT_NEAR(
      (EcefFromGeodetic({0.0, 90.0, 100.0}) - Eigen::Vector3d(0, kWgs84AM + 100.0, 0)).norm(), 0.0,
      kToleranceM);
  EXPECT_NEAR(
      (EcefFromGeodetic({-90.0, 0.0, -10.0}) - Eigen::Vector3d(0, 0, -kWgs84BM + 10.0)).norm(), 0.0,
      kToleranceM);
}

TEST(GeodeticTest, RoundTripOverRandomPoints) {
  std::mt19937 random(20240611);
  std::uniform_real_distribution<double> lat_deg(-89.9, 89.9);
  std::uniform_real_distribution<double> lon_deg(-180.0, 180.0);
  std::uniform_real_distribution<double> h_m(-500.0, 50000.0);
  for (int i = 0; i < 2000; ++i) {
    const Geodetic point{lat_deg(random), lon_deg(random), h_m(random)};
    const Geodetic back = GeodeticFromEcef(EcefFromGeodetic(point));
    ASSERT_NEAR(back.lat_deg, point.lat_deg, kToleranceDeg) << i;
    ASSERT_NEAR(WrapTo180Deg(back.lon_deg - point.lon_deg), 0.0, kToleranceDeg) << i;
    ASSERT_NEAR(back.h_ellipsoid_m, point.h_ellipsoid_m, kToleranceM) << i;
  }
}

TEST(GeodeticTest, EcefPointRoundTrip) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate_m(-8e6, 8e6);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d point_in_ecef_m(coordinate_m(random), coordinate_m(random),
                                          coordinate_m(random));
    if (point_in_ecef_m.norm() < 1e6) continue;  // deep inside the Earth: several solutions
    const Eigen::Vector3d back = EcefFromGeodetic(GeodeticFromEcef(point_in_ecef_m));
    ASSERT_NEAR((back - point_in_ecef_m).norm(), 0.0, kToleranceM) << i;
  }
}

TEST(GeodeticTest, LongitudeBeyond180IsTheSameMeridian) {
  const Eigen::Vector3d east = EcefFromGeodetic({10.0, -30.0, 5.0});
  const Eigen::Vector3d wrapped = EcefFromGeodetic({10.0, 330.0, 5.0});
  EXPECT_NEAR((east - wrapped).norm(), 0.0, kToleranceM);
}

TEST(GeodeticTest, EcefFromEnuRotationColumnsAreTheLocalAxes) {
  // East = (-sin lon, cos lon, 0), north = (-sin lat cos lon, -sin lat sin lon, cos lat),
  // up = (cos lat cos lon, cos lat sin lon, sin lat).
  const double lat_rad = RadFromDeg(48.2);
  const double lon_rad = RadFromDeg(16.37);
  Eigen::Matrix3d expected;
  expected.col(0) << -std::sin(lon_rad), std::cos(lon_rad), 0.0;
  expected.col(1) << -std::sin(lat_rad) * std::cos(lon_rad), -std::sin(lat_rad) * std::sin(lon_rad),
      std::cos(lat_rad);
  expected.col(2) << std::cos(lat_rad) * std::cos(lon_rad), std::cos(lat_rad) * std::sin(lon_rad),
      std::sin(lat_rad);
  const Eigen::Matrix3d ecef_from_enu = EcefFromEnuRotation({48.2, 16.37, 180.0});
  EXPECT_TRUE(IsRotationMatrix(ecef_from_enu));
  EXPECT_NEAR((ecef_from_enu - expected).norm(), 0.0, 1e-15);
}

TEST(GeodeticTest, InvalidInputThrowsNamingTheValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto expect_throw_with = [](const Geodetic& point, const std::string& text) {
    try {
      EcefFromGeodetic(point);
      ADD_FAILURE() << "no throw for " << text;
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(text), std::string::npos) << error.what();
    }
  };
  expect_throw_with({91.0, 0.0, 0.0}, "lat_deg = 91");
  expect_throw_with({-90.5, 0.0, 0.0}, "lat_deg = -90.5");
  expect_throw_with({nan, 0.0, 0.0}, "lat_deg = nan");
  expect_throw_with({0.0, 400.0, 0.0}, "lon_deg = 400");
  expect_throw_with({0.0, nan, 0.0}, "lon_deg = nan");
  expect_throw_with({0.0, 0.0, inf}, "h_ellipsoid_m = inf");
  EXPECT_THROW(EcefFromEnuRotation({95.0, 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(GeodeticFromEcef({nan, 0.0, 0.0}), std::invalid_argument);
  EXPECT_NO_THROW(CheckValidGeodetic({-90.0, -360.0, -1e4}));
  EXPECT_NO_THROW(CheckValidGeodetic({90.0, 360.0, 4e7}));
}

}  // namespace
}  // namespace boresight
