#include "calib/geodesy/local_tangent_frame.h"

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

TEST(LocalTangentFrameTest, EnuMatchesCartConvert) {
  const auto lines = ReadReferenceLines("cartconvert_reference.txt", "enu_from_geodetic", 9);
  ASSERT_GE(lines.size(), 10u);
  for (const auto& line : lines) {
    SCOPED_TRACE("cartconvert_reference.txt:" + std::to_string(line.line_number));
    const LocalTangentFrame frame({line.Number(0), line.Number(1), line.Number(2)});
    const Eigen::Vector3d point_in_enu_m =
        frame.EnuFromGeodetic({line.Number(3), line.Number(4), line.Number(5)});
    EXPECT_NEAR(point_in_enu_m.x(), line.Number(6), kToleranceM);
    EXPECT_NEAR(point_in_enu_m.y(), line.Number(7), kToleranceM);
    EXPECT_NEAR(point_in_enu_m.z(), line.Number(8), kToleranceM);
  }
}

TEST(LocalTangentFrameTest, GeodeticMatchesCartConvertReverse) {
  const auto lines = ReadReferenceLines("cartconvert_reference.txt", "geodetic_from_enu", 9);
  ASSERT_GE(lines.size(), 5u);
  for (const auto& line : lines) {
    SCOPED_TRACE("cartconvert_reference.txt:" + std::to_string(line.line_number));
    const LocalTangentFrame frame({line.Number(0), line.Number(1), line.Number(2)});
    const Geodetic point = frame.GeodeticFromEnu({line.Number(3), line.Number(4), line.Number(5)});
    EXPECT_NEAR(point.lat_deg, line.Number(6), kToleranceDeg);
    EXPECT_NEAR(point.lon_deg, line.Number(7), kToleranceDeg);
    EXPECT_NEAR(point.h_ellipsoid_m, line.Number(8), kToleranceM);
  }
}

TEST(LocalTangentFrameTest, NedIsExactlyEnuFromNedAppliedToEnu) {
  const auto lines = ReadReferenceLines("cartconvert_reference.txt", "enu_from_geodetic", 9);
  ASSERT_GE(lines.size(), 10u);
  for (const auto& line : lines) {
    SCOPED_TRACE("cartconvert_reference.txt:" + std::to_string(line.line_number));
    const LocalTangentFrame frame({line.Number(0), line.Number(1), line.Number(2)});
    const Geodetic point{line.Number(3), line.Number(4), line.Number(5)};
    const Eigen::Vector3d point_in_enu_m = frame.EnuFromGeodetic(point);
    const Eigen::Vector3d point_in_ned_m = frame.NedFromGeodetic(point);
    // Bit for bit: the NED point is the ENU point with x and y swapped and z negated.
    EXPECT_EQ(EnuFromNed() * point_in_ned_m, point_in_enu_m);
    EXPECT_EQ(point_in_ned_m.x(), point_in_enu_m.y());
    EXPECT_EQ(point_in_ned_m.y(), point_in_enu_m.x());
    EXPECT_EQ(point_in_ned_m.z(), -point_in_enu_m.z());
    // And against CartConvert directly: north, east, down.
    EXPECT_NEAR(point_in_ned_m.x(), line.Number(7), kToleranceM);
    EXPECT_NEAR(point_in_ned_m.y(), line.Number(6), kToleranceM);
    EXPECT_NEAR(point_in_ned_m.z(), -line.Number(8), kToleranceM);

    const Geodetic from_ned = frame.GeodeticFromNed(point_in_ned_m);
    const Geodetic from_enu = frame.GeodeticFromEnu(point_in_enu_m);
    EXPECT_EQ(from_ned.lat_deg, from_enu.lat_deg);
    EXPECT_EQ(from_ned.lon_deg, from_enu.lon_deg);
    EXPECT_EQ(from_ned.h_ellipsoid_m, from_enu.h_ellipsoid_m);

    EXPECT_EQ(frame.ecef_from_ned(), frame.ecef_from_enu() * EnuFromNed());
  }
}

TEST(LocalTangentFrameTest, UpAxisIsTheEllipsoidNormal) {
  // The ellipsoid x^2/a^2 + y^2/a^2 + z^2/b^2 = 1 has the outward normal (x/a^2, y/a^2, z/b^2)
  // at its point (x, y, z): the up axis of a level ENU frame must be that direction at the foot
  // point of the origin, and east must be horizontal (orthogonal to the polar axis).
  std::mt19937 random(11);
  std::uniform_real_distribution<double> lat_deg(-90.0, 90.0);
  std::uniform_real_distribution<double> lon_deg(-180.0, 180.0);
  std::uniform_real_distribution<double> h_m(-100.0, 10000.0);
  for (int i = 0; i < 200; ++i) {
    const Geodetic origin{lat_deg(random), lon_deg(random), h_m(random)};
    const LocalTangentFrame frame(origin);
    const Eigen::Vector3d foot_in_ecef_m = EcefFromGeodetic({origin.lat_deg, origin.lon_deg, 0.0});
    const Eigen::Vector3d normal_in_ecef =
        Eigen::Vector3d(foot_in_ecef_m.x() / (kWgs84AM * kWgs84AM),
                        foot_in_ecef_m.y() / (kWgs84AM * kWgs84AM),
                        foot_in_ecef_m.z() / (kWgs84BM * kWgs84BM))
            .normalized();
    const Eigen::Matrix3d& ecef_from_enu = frame.ecef_from_enu();
    ASSERT_TRUE(IsRotationMatrix(ecef_from_enu)) << i;
    EXPECT_NEAR((ecef_from_enu.col(2) - normal_in_ecef).norm(), 0.0, 1e-12) << i;
    EXPECT_NEAR(ecef_from_enu.col(0).z(), 0.0, 1e-15) << i;
    // The origin lies on the normal through its foot point, h_ellipsoid_m above it.
    EXPECT_NEAR(
        (frame.origin_in_ecef_m() - (foot_in_ecef_m + origin.h_ellipsoid_m * normal_in_ecef))
            .norm(),
        0.0, kToleranceM)
        << i;
    // NED down is minus up.
    EXPECT_NEAR((frame.ecef_from_ned().col(2) + normal_in_ecef).norm(), 0.0, 1e-12) << i;
  }
}

TEST(LocalTangentFrameTest, HeightChangeAtTheOriginIsPureUp) {
  const LocalTangentFrame frame({48.2, 16.37, 180.0});
  const Eigen::Vector3d point_in_enu_m = frame.EnuFromGeodetic({48.2, 16.37, 280.0});
  EXPECT_NEAR((point_in_enu_m - Eigen::Vector3d(0.0, 0.0, 100.0)).norm(), 0.0, kToleranceM);
  EXPECT_NEAR(
      (frame.NedFromGeodetic({48.2, 16.37, 280.0}) - Eigen::Vector3d(0.0, 0.0, -100.0)).norm(), 0.0,
      kToleranceM);
}

TEST(LocalTangentFrameTest, RoundTripsOverRandomPoints) {
  std::mt19937 random(20240611);
  std::uniform_real_distribution<double> lat_deg(-89.0, 89.0);
  std::uniform_real_distribution<double> lon_deg(-180.0, 180.0);
  std::uniform_real_distribution<double> offset_deg(-0.5, 0.5);
  std::uniform_real_distribution<double> h_m(-100.0, 5000.0);
  std::uniform_real_distribution<double> local_m(-50000.0, 50000.0);
  for (int i = 0; i < 500; ++i) {
    const Geodetic origin{lat_deg(random), lon_deg(random), h_m(random)};
    const LocalTangentFrame frame(origin);
    const Geodetic point{origin.lat_deg + offset_deg(random), origin.lon_deg + offset_deg(random),
                         h_m(random)};
    const Geodetic back = frame.GeodeticFromEnu(frame.EnuFromGeodetic(point));
    ASSERT_NEAR(back.lat_deg, point.lat_deg, kToleranceDeg) << i;
    ASSERT_NEAR(WrapTo180Deg(back.lon_deg - point.lon_deg), 0.0, kToleranceDeg) << i;
    ASSERT_NEAR(back.h_ellipsoid_m, point.h_ellipsoid_m, kToleranceM) << i;

    const Eigen::Vector3d point_in_enu_m(local_m(random), local_m(random), 0.01 * local_m(random));
    ASSERT_NEAR(
        (frame.EnuFromGeodetic(frame.GeodeticFromEnu(point_in_enu_m)) - point_in_enu_m).norm(), 0.0,
        kToleranceM)
        << i;
    const Eigen::Vector3d point_in_ned_m = EnuFromNed().transpose() * point_in_enu_m;
    ASSERT_NEAR(
        (frame.NedFromGeodetic(frame.GeodeticFromNed(point_in_ned_m)) - point_in_ned_m).norm(), 0.0,
        kToleranceM)
        << i;
  }
}

TEST(LocalTangentFrameTest, PosesMapLocalPointsToEcef) {
  const LocalTangentFrame frame({-33.45, -70.66, 550.0});
  const Geodetic point{-33.44, -70.65, 520.0};
  const Eigen::Vector3d point_in_ecef_m = EcefFromGeodetic(point);
  const Rigid3d ecef_from_enu = frame.ecef_from_enu_pose();
  const Rigid3d ecef_from_ned = frame.ecef_from_ned_pose();
  EXPECT_EQ(ecef_from_enu.translation, frame.origin_in_ecef_m());
  EXPECT_EQ(ecef_from_ned.translation, frame.origin_in_ecef_m());
  EXPECT_NEAR((ecef_from_enu * frame.EnuFromGeodetic(point) - point_in_ecef_m).norm(), 0.0,
              kToleranceM);
  EXPECT_NEAR((ecef_from_ned * frame.NedFromGeodetic(point) - point_in_ecef_m).norm(), 0.0,
              kToleranceM);
  EXPECT_NEAR((ecef_from_enu.Inverse() * point_in_ecef_m - frame.EnuFromGeodetic(point)).norm(),
              0.0, kToleranceM);
  EXPECT_NEAR((ecef_from_enu.rotation.toRotationMatrix() - frame.ecef_from_enu()).norm(), 0.0,
              1e-14);
}

TEST(LocalTangentFrameTest, InvalidInputThrows) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(LocalTangentFrame({90.1, 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(LocalTangentFrame({0.0, nan, 0.0}), std::invalid_argument);
  const LocalTangentFrame frame({48.2, 16.37, 180.0});
  EXPECT_THROW((void)frame.EnuFromGeodetic({-91.0, 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW((void)frame.GeodeticFromEnu({nan, 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW((void)frame.GeodeticFromNed({0.0, 0.0, nan}), std::invalid_argument);
}

}  // namespace
}  // namespace boresight
