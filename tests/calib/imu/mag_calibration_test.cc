// Magnetometer ellipsoid fit: recovers injected hard and soft iron.
#include "calib/imu/mag_calibration.h"

#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "calib/geometry/angles.h"
#include "calib/geometry/rotation.h"

namespace boresight {
namespace {

constexpr double kFieldGauss = 0.48;
const Eigen::Vector3d kOffsetGauss(0.12, -0.31, 0.07);

Eigen::Matrix3d SoftIron() {  // symmetric, positive definite: calibrated = W (raw - offset)
  Eigen::Matrix3d w;
  w << 1.10, 0.05, -0.03, 0.05, 0.92, 0.04, -0.03, 0.04, 1.02;
  return w;
}

// Raw samples of a box turned through directions on the sphere (or only a level circle).
std::vector<Eigen::Vector3d> RawSamples(int count, double noise_gauss, bool level_only,
                                        unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::Matrix3d raw_from_calibrated = SoftIron().inverse();
  std::vector<Eigen::Vector3d> raw;
  for (int i = 0; i < count; ++i) {
    Eigen::Vector3d direction(normal(rng), normal(rng), level_only ? 0.0 : normal(rng));
    direction.normalize();
    const Eigen::Vector3d noise(normal(rng), normal(rng), normal(rng));
    raw.push_back(raw_from_calibrated * (kFieldGauss * direction) + kOffsetGauss +
                  noise_gauss * noise);
  }
  return raw;
}

TEST(MagCalibrationTest, RecoversHardAndSoftIronWithoutNoise) {
  const MagCalibration fit = CalibrateMagnetometer(RawSamples(200, 0.0, false, 1), kFieldGauss);
  EXPECT_TRUE(fit.offset_in_imu_gauss.isApprox(kOffsetGauss, 1e-9));
  EXPECT_TRUE(fit.soft_iron.isApprox(SoftIron(), 1e-9));
  EXPECT_LT(fit.rms_residual_gauss, 1e-10);
  EXPECT_NEAR(fit.coverage, 1.0 / 3.0, 0.05);
  EXPECT_EQ(fit.sample_count, 200);
}

TEST(MagCalibrationTest, RecoversHardAndSoftIronWithNoise) {
  // 2 mG noise (0.4 % of the field), 2000 samples.
  const auto raw = RawSamples(2000, 0.002, false, 2);
  const MagCalibration fit = CalibrateMagnetometer(raw, kFieldGauss);
  EXPECT_LT((fit.offset_in_imu_gauss - kOffsetGauss).norm(), 3e-4);  // 0.3 mG
  EXPECT_LT((fit.soft_iron - SoftIron()).cwiseAbs().maxCoeff(), 2e-3);
  EXPECT_NEAR(fit.rms_residual_gauss, 0.002, 3e-4);  // the radial part of the noise
  // Calibrated samples have the field strength.
  for (int i = 0; i < 10; ++i) {
    EXPECT_NEAR(ApplyMagCalibration(fit, raw[i]).norm(), kFieldGauss, 0.01);
  }
}

TEST(MagCalibrationTest, RefinementIsNoWorseThanTheAlgebraicFit) {
  const auto raw = RawSamples(500, 0.004, false, 3);
  MagCalibrationOptions algebraic;
  algebraic.refine = false;
  const MagCalibration coarse = CalibrateMagnetometer(raw, kFieldGauss, algebraic);
  const MagCalibration refined = CalibrateMagnetometer(raw, kFieldGauss);
  EXPECT_LE(refined.rms_residual_gauss, coarse.rms_residual_gauss + 1e-12);
}

TEST(MagCalibrationTest, LevelTurnOnlyIsRejected) {
  EXPECT_THROW(CalibrateMagnetometer(RawSamples(300, 0.001, true, 4), kFieldGauss),
               std::runtime_error);
}

TEST(MagCalibrationTest, RejectsBadInput) {
  EXPECT_THROW(CalibrateMagnetometer(RawSamples(20, 0.0, false, 5), kFieldGauss),
               std::invalid_argument);
  EXPECT_THROW(CalibrateMagnetometer(RawSamples(100, 0.0, false, 5), 0.0), std::invalid_argument);
  auto raw = RawSamples(100, 0.0, false, 6);
  raw[17].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(CalibrateMagnetometer(raw, kFieldGauss), std::invalid_argument);
  std::vector<MagSample> samples(100);
  const auto points = RawSamples(100, 0.0, false, 7);
  for (int i = 0; i < 100; ++i) {
    samples[i].mag_in_imu_gauss = points[i];
    samples[i].instance = i < 60 ? 0 : 1;
  }
  EXPECT_EQ(CalibrateMagnetometer(samples, kFieldGauss).sample_count, 60);
}

}  // namespace
}  // namespace boresight
