// Measurement models of the attitude filter: zero residual at the truth, and Jacobians equal to
// central differences of the residual under error-state perturbations (filter_state.h).
#include "calib/imu/filter_measurements.h"

#include <cmath>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "calib/geometry/angles.h"
#include "calib/geometry/rotation.h"

namespace boresight {
namespace {

using Error15 = Eigen::Matrix<double, kNavigationStateSize, 1>;

NominalState RandomState(std::mt19937_64* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  NominalState s;
  s.ned_from_imu = Eigen::Quaterniond(
      NedFromBody({u(*rng) * kPi, u(*rng) * RadFromDeg(60.0), u(*rng) * RadFromDeg(80.0)}));
  s.gyro_bias_in_imu_rad_s = 0.01 * Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
  s.accel_bias_in_imu_m_s2 = 0.3 * Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
  s.velocity_in_ned_m_s = 5.0 * Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
  s.position_in_ned_m = 50.0 * Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
  return s;
}

// Numerical Jacobian of residual(InjectError(state, delta)) with respect to delta. The residual
// is measured - predicted, so its derivative is minus the derivative of the prediction; the
// models' Jacobians are those of the prediction, i.e. residual(x + d) = residual(x) - H d.
template <int M>
Eigen::Matrix<double, M, kNavigationStateSize> NumericJacobian(
    const NominalState& state,
    const std::function<Eigen::Matrix<double, M, 1>(const NominalState&)>& residual) {
  Eigen::Matrix<double, M, kNavigationStateSize> j;
  constexpr double h = 1e-6;
  for (int k = 0; k < kNavigationStateSize; ++k) {
    Error15 d = Error15::Zero();
    d[k] = h;
    const auto plus = residual(InjectError<kNavigationStateSize>(state, d));
    const auto minus = residual(InjectError<kNavigationStateSize>(state, (-d).eval()));
    j.col(k) = -(plus - minus) / (2.0 * h);
  }
  return j;
}

TEST(FilterMeasurementsTest, GravityResidualIsZeroAtRestAndMatchesItsJacobian) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const NominalState truth = RandomState(&rng);
    const Eigen::Matrix3d r = truth.ned_from_imu.toRotationMatrix();
    const double g = 9.80665;
    const Eigen::Vector3d f_in_imu =
        -r.transpose() * Eigen::Vector3d(0, 0, g) + truth.accel_bias_in_imu_m_s2;
    // One sample: mean of ned_from_imu * f over the epoch is r * f.
    const Eigen::Vector3d mean_force_in_ned = r * f_in_imu;
    EXPECT_LT(GravityResidual(mean_force_in_ned, r, truth, g).residual.norm(), 1e-12);
    // The measured mean is fixed; the nominal attitude enters through the rotation used to
    // form it, so recompute it from the perturbed state as the filter does.
    auto residual = [&](const NominalState& s) {
      const Eigen::Matrix3d rs = s.ned_from_imu.toRotationMatrix();
      return Eigen::Vector3d(GravityResidual(rs * f_in_imu, rs, s, g).residual);
    };
    const Residual3 at = GravityResidual(mean_force_in_ned, r, truth, g);
    const auto numeric = NumericJacobian<3>(truth, residual);
    EXPECT_LT((at.jacobian - numeric).cwiseAbs().maxCoeff(), 1e-6) << trial;
  }
}

TEST(FilterMeasurementsTest, MagneticHeadingMatchesItsJacobianAndTheDeclination) {
  std::mt19937_64 rng(5);
  const double declination = RadFromDeg(4.0);
  const double inclination = RadFromDeg(64.0);
  const Eigen::Vector3d mag_in_ned(
      0.2 * std::cos(inclination) / std::cos(inclination) * std::cos(declination),
      0.2 * std::sin(declination), 0.2 * std::tan(inclination));
  for (int trial = 0; trial < 20; ++trial) {
    const NominalState truth = RandomState(&rng);
    const Eigen::Vector3d mag_in_imu = truth.ned_from_imu.conjugate() * mag_in_ned;
    const MagneticHeadingResidual at = MagneticHeadingResidualOf(mag_in_imu, truth, declination);
    EXPECT_NEAR(at.heading.residual, 0.0, 1e-12);
    EXPECT_NEAR(at.horizontal_ratio, std::cos(inclination), 1e-12);
    auto residual = [&](const NominalState& s) {
      return Eigen::Matrix<double, 1, 1>(
          MagneticHeadingResidualOf(mag_in_imu, s, declination).heading.residual);
    };
    EXPECT_LT((at.heading.jacobian - NumericJacobian<1>(truth, residual)).cwiseAbs().maxCoeff(),
              1e-6)
        << trial;
  }
  // A box 10 deg further east than its nominal yaw: the residual is +10 deg.
  NominalState nominal;
  nominal.ned_from_imu = Eigen::Quaterniond(NedFromBody({RadFromDeg(20.0), 0.0, 0.0}));
  const Eigen::Vector3d seen = NedFromBody({RadFromDeg(30.0), 0.0, 0.0}).transpose() * mag_in_ned;
  EXPECT_NEAR(MagneticHeadingResidualOf(seen, nominal, declination).heading.residual,
              RadFromDeg(10.0), 1e-12);
}

TEST(FilterMeasurementsTest, HeadingResidualMatchesItsJacobian) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const NominalState state = RandomState(&rng);
    const YawPitchRoll ypr = YawPitchRollFromNedFromBody(state.ned_from_imu.toRotationMatrix());
    const Residual1 at = HeadingResidual(ypr.yaw_rad + 0.01, state);
    EXPECT_NEAR(at.residual, 0.01, 1e-9);
    auto residual = [&](const NominalState& s) {
      return Eigen::Matrix<double, 1, 1>(HeadingResidual(ypr.yaw_rad + 0.01, s).residual);
    };
    EXPECT_LT((at.jacobian - NumericJacobian<1>(state, residual)).cwiseAbs().maxCoeff(), 1e-6)
        << trial;
  }
}

TEST(FilterMeasurementsTest, GnssResidualsMatchTheirJacobiansWithALeverArm) {
  std::mt19937_64 rng(9);
  const Eigen::Vector3d lever_in_imu_m(0.3, -0.1, -0.25);
  const Eigen::Vector3d gyro_in_imu_rad_s(0.3, -0.2, 0.5);
  for (int trial = 0; trial < 10; ++trial) {
    const NominalState state = RandomState(&rng);
    const Eigen::Vector3d antenna_in_ned =
        state.position_in_ned_m + state.ned_from_imu * lever_in_imu_m;
    const Eigen::Vector3d antenna_velocity =
        state.velocity_in_ned_m_s + state.ned_from_imu * gyro_in_imu_rad_s.cross(lever_in_imu_m);
    const Residual3 p = GnssPositionResidual(antenna_in_ned, state, lever_in_imu_m);
    const Residual3 v =
        GnssVelocityResidual(antenna_velocity, state, gyro_in_imu_rad_s, lever_in_imu_m);
    EXPECT_LT(p.residual.norm(), 1e-12);
    EXPECT_LT(v.residual.norm(), 1e-12);
    auto position = [&](const NominalState& s) {
      return Eigen::Vector3d(GnssPositionResidual(antenna_in_ned, s, lever_in_imu_m).residual);
    };
    auto velocity = [&](const NominalState& s) {
      return Eigen::Vector3d(
          GnssVelocityResidual(antenna_velocity, s, gyro_in_imu_rad_s, lever_in_imu_m).residual);
    };
    EXPECT_LT((p.jacobian - NumericJacobian<3>(state, position)).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((v.jacobian - NumericJacobian<3>(state, velocity)).cwiseAbs().maxCoeff(), 1e-6);
  }
}

}  // namespace
}  // namespace boresight
