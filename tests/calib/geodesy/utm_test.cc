#include "calib/geodesy/utm.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "calib/geodesy/local_tangent_frame.h"
#include "calib/geometry/angles.h"
#include "reference_lines.h"

namespace boresight {
namespace {

using testing::ReadReferenceLines;

constexpr double kToleranceM = 1e-6;
constexpr double kToleranceDeg = 1e-9;

// "33n" -> zone 33, northern.
void ParseZone(const std::string& text, int& zone, bool& northern) {
  zone = std::stoi(text.substr(0, text.size() - 1));
  ASSERT_TRUE(text.back() == 'n' || text.back() == 's') << text;
  northern = text.back() == 'n';
}

TEST(UtmTest, ForwardMatchesGeoConvert) {
  const auto lines = ReadReferenceLines("geoconvert_reference.txt", "utm_from_geodetic", 8);
  ASSERT_GE(lines.size(), 10u);
  for (const auto& line : lines) {
    SCOPED_TRACE("geoconvert_reference.txt:" + std::to_string(line.line_number));
    int zone = 0;
    bool northern = true;
    ParseZone(line.fields[3], zone, northern);
    const Geodetic point{line.Number(0), line.Number(1), 123.5};
    const int forced_zone = std::stoi(line.fields[2]);
    const UtmPoint utm = UtmFromGeodetic(point, forced_zone);
    EXPECT_EQ(utm.zone, zone);
    EXPECT_EQ(utm.northern, northern);
    EXPECT_NEAR(utm.easting_m, line.Number(4), kToleranceM);
    EXPECT_NEAR(utm.northing_m, line.Number(5), kToleranceM);
    EXPECT_EQ(utm.h_ellipsoid_m, 123.5);

    const UtmGridFactors factors = UtmGridFactorsFromGeodetic(point, forced_zone);
    EXPECT_NEAR(DegFromRad(factors.meridian_convergence_rad), line.Number(6), kToleranceDeg);
    EXPECT_NEAR(factors.scale_factor, line.Number(7), 1e-12);
    const UtmGridFactors factors_at_utm = UtmGridFactorsFromUtm(utm);
    EXPECT_NEAR(DegFromRad(factors_at_utm.meridian_convergence_rad), line.Number(6), kToleranceDeg);
    EXPECT_NEAR(factors_at_utm.scale_factor, line.Number(7), 1e-12);

    // GeoConvert's printed grid coordinates lead back to the input.
    const Geodetic back = GeodeticFromUtm({zone, northern, line.Number(4), line.Number(5), -7.0});
    EXPECT_NEAR(back.lat_deg, point.lat_deg, kToleranceDeg);
    EXPECT_NEAR(back.lon_deg, point.lon_deg, kToleranceDeg);
    EXPECT_EQ(back.h_ellipsoid_m, -7.0);
  }
}

TEST(UtmTest, ReverseMatchesGeoConvert) {
  const auto lines = ReadReferenceLines("geoconvert_reference.txt", "geodetic_from_utm", 5);
  ASSERT_GE(lines.size(), 5u);
  for (const auto& line : lines) {
    SCOPED_TRACE("geoconvert_reference.txt:" + std::to_string(line.line_number));
    UtmPoint utm;
    ParseZone(line.fields[0], utm.zone, utm.northern);
    utm.easting_m = line.Number(1);
    utm.northing_m = line.Number(2);
    const Geodetic point = GeodeticFromUtm(utm);
    EXPECT_NEAR(point.lat_deg, line.Number(3), kToleranceDeg);
    EXPECT_NEAR(point.lon_deg, line.Number(4), kToleranceDeg);
  }
}

TEST(UtmTest, StandardZonesAndHemispheres) {
  // Zone = floor((lon + 180) / 6) + 1 outside the Norway/Svalbard exceptions.
  EXPECT_EQ(UtmFromGeodetic({48.2, 16.37, 0.0}).zone, 33);
  EXPECT_EQ(UtmFromGeodetic({48.2, -0.01, 0.0}).zone, 30);
  EXPECT_EQ(UtmFromGeodetic({48.2, 0.0, 0.0}).zone, 31);
  EXPECT_EQ(UtmFromGeodetic({-10.0, -179.9, 0.0}).zone, 1);
  EXPECT_EQ(UtmFromGeodetic({-10.0, 179.9, 0.0}).zone, 60);
  EXPECT_EQ(UtmFromGeodetic({60.5, 5.0, 0.0}).zone, 32);   // Norway exception (31V -> 32V)
  EXPECT_EQ(UtmFromGeodetic({78.0, 10.0, 0.0}).zone, 33);  // Svalbard (33X)
  EXPECT_TRUE(UtmFromGeodetic({0.0, 3.0, 0.0}).northern);
  EXPECT_FALSE(UtmFromGeodetic({-1e-9, 3.0, 0.0}).northern);
  // On the central meridian: easting exactly the false easting, scale 0.9996, no convergence.
  const UtmPoint central = UtmFromGeodetic({45.0, 15.0, 0.0});
  EXPECT_NEAR(central.easting_m, 500000.0, kToleranceM);
  EXPECT_NEAR(UtmGridFactorsFromGeodetic({45.0, 15.0, 0.0}).scale_factor, 0.9996, 1e-12);
  EXPECT_NEAR(UtmGridFactorsFromGeodetic({45.0, 15.0, 0.0}).meridian_convergence_rad, 0.0, 1e-15);
}

TEST(UtmTest, RoundTripOverRandomPoints) {
  std::mt19937 random(20240611);
  std::uniform_real_distribution<double> lat_deg(-80.0, 84.0);
  std::uniform_real_distribution<double> lon_deg(-180.0, 180.0);
  std::uniform_real_distribution<double> h_m(-100.0, 9000.0);
  int neighbour_checks = 0;
  for (int i = 0; i < 2000; ++i) {
    const Geodetic point{lat_deg(random), lon_deg(random), h_m(random)};
    const UtmPoint utm = UtmFromGeodetic(point);
    const Geodetic back = GeodeticFromUtm(utm);
    ASSERT_NEAR(back.lat_deg, point.lat_deg, kToleranceDeg) << i;
    ASSERT_NEAR(WrapTo180Deg(back.lon_deg - point.lon_deg), 0.0, kToleranceDeg) << i;
    ASSERT_EQ(back.h_ellipsoid_m, point.h_ellipsoid_m) << i;
    // Within 1 deg of a zone edge, the neighbouring zone (central meridian at most 4 deg away)
    // covers the point as well. South of Norway's exception the zone follows the longitude.
    const double from_central_meridian_deg = WrapTo180Deg(point.lon_deg - (6.0 * utm.zone - 183));
    if (std::abs(point.lat_deg) < 56.0 && std::abs(from_central_meridian_deg) > 2.0) {
      int neighbour = from_central_meridian_deg > 0.0 ? utm.zone + 1 : utm.zone - 1;
      if (neighbour == 61) neighbour = 1;
      if (neighbour == 0) neighbour = 60;
      const UtmPoint other = UtmFromGeodetic(point, neighbour);
      ASSERT_EQ(other.zone, neighbour);
      const Geodetic back_other = GeodeticFromUtm(other);
      ASSERT_NEAR(back_other.lat_deg, point.lat_deg, kToleranceDeg) << i;
      ASSERT_NEAR(WrapTo180Deg(back_other.lon_deg - point.lon_deg), 0.0, kToleranceDeg) << i;
      ++neighbour_checks;
    }
  }
  EXPECT_GT(neighbour_checks, 200);
}

TEST(UtmTest, ConvergenceIsTheTrueAzimuthOfGridNorth) {
  // Step 1 m along grid north, then measure that step in the ENU frame at the start point: its
  // true azimuth is the meridian convergence, its length 1 m / k (grid / ellipsoid distance).
  const Geodetic points[] = {
      {48.2, 16.37, 0.0}, {48.2, 11.9, 0.0}, {-33.45, -70.66, 0.0}, {60.5, 5.0, 0.0}, {-75, 1, 0}};
  for (const Geodetic& point : points) {
    SCOPED_TRACE(std::to_string(point.lat_deg) + " " + std::to_string(point.lon_deg));
    const UtmPoint start = UtmFromGeodetic(point);
    UtmPoint step = start;
    step.northing_m += 1.0;
    const Eigen::Vector3d step_in_enu_m =
        LocalTangentFrame(point).EnuFromGeodetic(GeodeticFromUtm(step));
    const double true_azimuth_rad = std::atan2(step_in_enu_m.x(), step_in_enu_m.y());
    const UtmGridFactors factors = UtmGridFactorsFromGeodetic(point);
    EXPECT_GT(std::abs(factors.meridian_convergence_rad), 1e-3);
    EXPECT_NEAR(WrapToPiRad(true_azimuth_rad - factors.meridian_convergence_rad), 0.0, 1e-7);
    EXPECT_NEAR(WrapToPiRad(TrueFromGridAzimuthRad(0.0, factors.meridian_convergence_rad) -
                            true_azimuth_rad),
                0.0, 1e-7);
    EXPECT_NEAR(step_in_enu_m.head<2>().norm(), 1.0 / factors.scale_factor, 1e-7);
  }
}

TEST(UtmTest, AzimuthConversionsInvertAndWrap) {
  const double gamma_rad = RadFromDeg(1.0213893722691);
  EXPECT_NEAR(TrueFromGridAzimuthRad(RadFromDeg(90.0), gamma_rad), RadFromDeg(91.0213893722691),
              1e-15);
  EXPECT_NEAR(TrueFromGridAzimuthRad(RadFromDeg(359.5), gamma_rad), RadFromDeg(0.5213893722691),
              1e-12);
  EXPECT_NEAR(GridFromTrueAzimuthRad(RadFromDeg(0.5), gamma_rad), RadFromDeg(359.4786106277309),
              1e-12);
  for (double azimuth_deg = 0.0; azimuth_deg < 360.0; azimuth_deg += 7.5) {
    const double grid_rad = RadFromDeg(azimuth_deg);
    EXPECT_NEAR(WrapToPiRad(GridFromTrueAzimuthRad(TrueFromGridAzimuthRad(grid_rad, -gamma_rad),
                                                   -gamma_rad) -
                            grid_rad),
                0.0, 1e-14);
  }
}

TEST(UtmTest, InvalidInputThrowsNamingTheValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto expect_message = [](auto&& call, const std::string& text) {
    try {
      call();
      ADD_FAILURE() << "no throw for " << text;
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(text), std::string::npos) << error.what();
    }
  };
  expect_message([] { UtmFromGeodetic({91.0, 0.0, 0.0}); }, "lat_deg = 91");
  expect_message([] { UtmFromGeodetic({48.2, 16.37, 0.0}, 61); }, "61");
  expect_message([] { UtmFromGeodetic({48.2, 16.37, 0.0}, 0); }, "zone 0");
  expect_message([] { UtmFromGeodetic({48.2, 16.37, 0.0}, -2); }, "zone -2");
  // Zone 32's central meridian is 9 deg: 16.37 deg is beyond its 1000 km easting limit.
  expect_message([] { UtmFromGeodetic({48.2, 16.37, 0.0}, 32); }, "16.37");
  // Polar regions (UPS) are not covered.
  expect_message([] { UtmFromGeodetic({89.0, 10.0, 0.0}); }, "89");
  expect_message([] { GeodeticFromUtm({0, true, 500000.0, 0.0, 0.0}); }, "zone 0");
  expect_message([] { GeodeticFromUtm({61, true, 500000.0, 0.0, 0.0}); }, "zone 61");
  expect_message([] { GeodeticFromUtm({33, true, 1500000.0, 0.0, 0.0}); }, "1500000");
  expect_message([&] { GeodeticFromUtm({33, true, nan, 0.0, 0.0}); }, "easting_m = nan");
  EXPECT_THROW(UtmGridFactorsFromGeodetic({nan, 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(UtmGridFactorsFromUtm(UtmPoint{33, false, 500000.0, 20000000.0, 0.0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace boresight
