// Strapdown integration against analytic attitudes: constant rates, coning, the Earth rate.
#include "calib/imu/strapdown.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "calib/geometry/angles.h"
#include "calib/geometry/rotation.h"

namespace boresight {
namespace {

constexpr double kRateHz = 200.0;
constexpr double kDurationS = 600.0;  // ten minutes
const double kMaxErrorRad = RadFromDeg(0.01);

// Classic coning: ned_from_imu(t) = Rz(W t) Rx(beta) Rz(-W t). Its body rate is
// W (-sin(beta) sin(W t), sin(beta) cos(W t), cos(beta) - 1).
struct Coning {
  double cone_rate_rad_s = 2.0 * kPi * 0.5;
  double half_angle_rad = RadFromDeg(10.0);
  [[nodiscard]] Eigen::Quaterniond NedFromImu(double t_s) const {
    return Eigen::Quaterniond(RotZ(cone_rate_rad_s * t_s) * RotX(half_angle_rad) *
                              RotZ(-cone_rate_rad_s * t_s));
  }
  [[nodiscard]] Eigen::Vector3d GyroInImuRad_s(double t_s) const {
    const double a = cone_rate_rad_s * t_s;
    return cone_rate_rad_s * Eigen::Vector3d(-std::sin(half_angle_rad) * std::sin(a),
                                             std::sin(half_angle_rad) * std::cos(a),
                                             std::cos(half_angle_rad) - 1.0);
  }
};

double MaxErrorOverConing(const Coning& coning, bool coning_correction, bool quadratic_rate) {
  StrapdownOptions options;
  options.coning_correction = coning_correction;
  options.quadratic_rate = quadratic_rate;
  Strapdown strapdown(options);
  strapdown.Reset(0.0, coning.NedFromImu(0.0), coning.GyroInImuRad_s(0.0));
  double max_error_rad = 0.0;
  const int steps = static_cast<int>(kDurationS * kRateHz);
  for (int k = 1; k <= steps; ++k) {
    const double t_s = k / kRateHz;
    strapdown.Update(t_s, coning.GyroInImuRad_s(t_s));
    if (k % 200 == 0) {
      max_error_rad = std::max(max_error_rad,
                               GeodesicAngleRad(strapdown.ned_from_imu(), coning.NedFromImu(t_s)));
    }
  }
  return max_error_rad;
}

TEST(StrapdownTest, ConstantRateIsExactOverTenMinutes) {
  const Eigen::Vector3d gyro_in_imu_rad_s(0.3, -0.7, 1.1);
  const Eigen::Quaterniond start(NedFromBody({RadFromDeg(40.0), RadFromDeg(-10.0), 0.2}));
  Strapdown strapdown;
  strapdown.Reset(0.0, start, gyro_in_imu_rad_s);
  const int steps = static_cast<int>(kDurationS * kRateHz);
  double max_error_rad = 0.0;
  for (int k = 1; k <= steps; ++k) {
    const double t_s = k / kRateHz;
    strapdown.Update(t_s, gyro_in_imu_rad_s);
    if (k % 1000 == 0) {
      const Eigen::Quaterniond truth =
          start * QuaternionFromRotationVector(gyro_in_imu_rad_s * t_s);
      max_error_rad = std::max(max_error_rad, GeodesicAngleRad(strapdown.ned_from_imu(), truth));
    }
  }
  EXPECT_LT(max_error_rad, kMaxErrorRad);
  EXPECT_LT(max_error_rad, 1e-8);  // only rounding: the step is an exact exponential
}

TEST(StrapdownTest, ConingMotionStaysWithinOneHundredthOfADegree) {
  const Coning coning;
  EXPECT_LT(MaxErrorOverConing(coning, /*coning_correction=*/true, /*quadratic_rate=*/true),
            kMaxErrorRad);
  // The trapezoid alone loses the cone amplitude to O(dt^2) and drifts past the limit.
  EXPECT_GT(MaxErrorOverConing(coning, true, /*quadratic_rate=*/false), kMaxErrorRad);
}

TEST(StrapdownTest, ConingCorrectionRemovesTheConingDrift) {
  Coning coning;
  coning.cone_rate_rad_s = 2.0 * kPi * 2.0;  // fast coning: 2 Hz at 10 deg
  const double with_rad = MaxErrorOverConing(coning, true, true);
  const double without_rad = MaxErrorOverConing(coning, false, true);
  EXPECT_LT(with_rad, kMaxErrorRad);
  EXPECT_GT(without_rad, 10.0 * with_rad);
}

TEST(StrapdownTest, EarthRateKeepsAStaticBoxStill) {
  const double latitude_rad = RadFromDeg(50.9);
  const Eigen::Quaterniond ned_from_imu(NedFromBody({RadFromDeg(123.0), 0.05, -0.03}));
  // A perfect gyro at rest senses the Earth rate.
  const Eigen::Vector3d gyro_in_imu_rad_s =
      ned_from_imu.conjugate() * EarthRateInNedRad_s(latitude_rad);
  StrapdownOptions options;
  options.use_earth_rate = true;
  options.latitude_rad = latitude_rad;
  std::vector<ImuSample> imu(static_cast<std::size_t>(kDurationS * kRateHz) + 1);
  for (std::size_t i = 0; i < imu.size(); ++i) {
    imu[i].t_log_s = static_cast<double>(i) / kRateHz;
    imu[i].gyro_in_imu_rad_s = gyro_in_imu_rad_s;
  }
  const auto with_earth = IntegrateGyros(imu, ned_from_imu, Eigen::Vector3d::Zero(), options);
  EXPECT_LT(GeodesicAngleRad(with_earth.back(), ned_from_imu), 1e-9);
  options.use_earth_rate = false;
  const auto without_earth = IntegrateGyros(imu, ned_from_imu, Eigen::Vector3d::Zero(), options);
  // Ignoring it, the box appears to turn by the Earth rate times ten minutes (0.0438 rad).
  EXPECT_NEAR(GeodesicAngleRad(without_earth.back(), ned_from_imu), kEarthRateRad_s * kDurationS,
              1e-6);
}

TEST(StrapdownTest, ConingIncrementMatchesTheBortzTerm) {
  const Eigen::Vector3d w0(1.0, 0.0, 0.0);
  const Eigen::Vector3d w1(0.0, 1.0, 0.0);
  const Eigen::Vector3d phi = RotationIncrementRad(w0, w1, 0.1, true);
  EXPECT_NEAR(phi.x(), 0.05, 1e-15);
  EXPECT_NEAR(phi.y(), 0.05, 1e-15);
  EXPECT_NEAR(phi.z(), 0.01 / 12.0, 1e-15);
  EXPECT_NEAR(RotationIncrementRad(w0, w1, 0.1, false).z(), 0.0, 1e-15);
}

TEST(StrapdownTest, QuadraticWeightsIntegrateAParabolaExactly) {
  // w(t) = 1 + 2 t + 3 t^2 (per axis x) sampled at -0.02, 0, 0.01: integral over [0, 0.01].
  auto rate = [](double t) { return Eigen::Vector3d(1.0 + 2.0 * t + 3.0 * t * t, 0.0, 0.0); };
  const Eigen::Vector3d phi = RotationIncrementRad(rate(-0.02), 0.02, rate(0.0), rate(0.01), 0.01,
                                                   /*coning_correction=*/false);
  EXPECT_NEAR(phi.x(), 0.01 + 0.01 * 0.01 + 0.01 * 0.01 * 0.01, 1e-16);
}

TEST(StrapdownTest, BiasIsSubtractedBeforeIntegration) {
  const Eigen::Vector3d bias_in_imu_rad_s(0.01, -0.02, 0.03);
  std::vector<ImuSample> imu(201);
  for (std::size_t i = 0; i < imu.size(); ++i) {
    imu[i].t_log_s = 10.0 + static_cast<double>(i) / kRateHz;
    imu[i].gyro_in_imu_rad_s = bias_in_imu_rad_s;
  }
  const auto attitude = IntegrateGyros(imu, Eigen::Quaterniond::Identity(), bias_in_imu_rad_s);
  ASSERT_EQ(attitude.size(), imu.size());
  EXPECT_LT(GeodesicAngleRad(attitude.back(), Eigen::Quaterniond::Identity()), 1e-15);
}

TEST(StrapdownTest, RejectsTimeThatDoesNotAdvanceAndGaps) {
  Strapdown strapdown;
  EXPECT_THROW(strapdown.Update(1.0, Eigen::Vector3d::Zero()), std::logic_error);
  strapdown.Reset(1.0, Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero());
  EXPECT_THROW(strapdown.Update(1.0, Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(strapdown.Update(0.5, Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(strapdown.Update(1.5, Eigen::Vector3d::Zero()), std::invalid_argument);  // gap
  strapdown.Update(1.005, Eigen::Vector3d::Zero());
  EXPECT_DOUBLE_EQ(strapdown.t_log_s(), 1.005);
}

}  // namespace
}  // namespace boresight
