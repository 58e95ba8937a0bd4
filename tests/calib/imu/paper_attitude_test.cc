// The paper's baseline on synthetic streams with known attitude: alignment, the tilt gates,
// heading from the magnetometer and from the GNSS course.
#include "calib/imu/paper_attitude.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <gtest/gtest.h>

#include "calib/geometry/angles.h"
#include "calib/geometry/rotation.h"
#include "synthetic_imu.h"

namespace boresight {
namespace {

using testing::ImuErrors;
using testing::Motion;
using testing::SimulateImu;
using testing::SimulateMag;

const Eigen::Vector3d kFieldInNed = testing::FieldInNedGauss(0.19, 0.44, RadFromDeg(2.5));

double TiltErrorRad(const Eigen::Quaterniond& estimate, const Eigen::Quaterniond& truth) {
  // Angle between the estimated and the true down direction seen in imu.
  const Eigen::Vector3d down_estimate = estimate.conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d down_truth = truth.conjugate() * Eigen::Vector3d::UnitZ();
  return std::atan2(down_estimate.cross(down_truth).norm(), down_estimate.dot(down_truth));
}

double YawErrorRad(const Eigen::Quaterniond& estimate, const Eigen::Quaterniond& truth) {
  return WrapToPiRad(YawPitchRollFromNedFromBody(estimate.toRotationMatrix()).yaw_rad -
                     YawPitchRollFromNedFromBody(truth.toRotationMatrix()).yaw_rad);
}

TEST(AlignmentTest, RecoversRollPitchAndMagneticYaw) {
  const YawPitchRoll truth{RadFromDeg(200.0), RadFromDeg(-5.0), RadFromDeg(10.0)};
  const Eigen::Quaterniond ned_from_imu(NedFromBody(truth));
  const Eigen::Vector3d f = testing::SpecificForceInImu(ned_from_imu, Eigen::Vector3d::Zero());
  const Eigen::Vector3d m = ned_from_imu.conjugate() * kFieldInNed;
  AlignmentOptions options;
  options.declination_rad = RadFromDeg(2.5);
  const InitialAlignment alignment = AlignFromStatic(f, m, options);
  EXPECT_EQ(alignment.yaw_source, YawSource::kMagnetometer);
  EXPECT_NEAR(alignment.angles.roll_rad, truth.roll_rad, 1e-12);
  EXPECT_NEAR(alignment.angles.pitch_rad, truth.pitch_rad, 1e-12);
  EXPECT_NEAR(alignment.angles.yaw_rad, truth.yaw_rad, 1e-12);
  EXPECT_LT(GeodesicAngleRad(alignment.ned_from_imu, ned_from_imu), 1e-12);
  // A level box reads f_z = -g: roll and pitch zero.
  const YawPitchRoll level = LevelFromSpecificForce({0.0, 0.0, -9.81});
  EXPECT_DOUBLE_EQ(level.roll_rad, 0.0);
  EXPECT_DOUBLE_EQ(level.pitch_rad, 0.0);
  // Nose up 30 deg: x reads +g sin(30).
  EXPECT_NEAR(LevelFromSpecificForce({4.905, 0.0, -8.4957}).pitch_rad, RadFromDeg(30.0), 1e-4);
  options.given_yaw_rad = RadFromDeg(-90.0);
  const InitialAlignment given = AlignFromStatic(f, m, options);
  EXPECT_EQ(given.yaw_source, YawSource::kGiven);
  EXPECT_NEAR(given.angles.yaw_rad, RadFromDeg(270.0), 1e-12);
  EXPECT_EQ(AlignFromStatic(f, std::nullopt, {}).yaw_source, YawSource::kNone);
  EXPECT_THROW(LevelFromSpecificForce(Eigen::Vector3d::Zero()), std::invalid_argument);
}

// Level box heading 30 deg, at rest for 10 s, then pushed north and back with 4 m/s^2 square
// pulses (|f| - g = 0.78 m/s^2) while its attitude stays constant.
Motion AcceleratingBox() {
  const Eigen::Quaterniond ned_from_imu(NedFromBody({RadFromDeg(30.0), RadFromDeg(2.0), 0.0}));
  return {[=](double) { return ned_from_imu; },
          [](double) -> Eigen::Vector3d { return Eigen::Vector3d::Zero(); },
          [](double t) -> Eigen::Vector3d {
            if (t < 10.0) return Eigen::Vector3d::Zero();
            const double phase = std::fmod(t - 10.0, 4.0);
            return Eigen::Vector3d(phase < 2.0 ? 4.0 : -4.0, 0.0, 0.0);
          }};
}

TEST(PaperAttitudeTest, AccelerationGateProtectsRollAndPitch) {
  const Motion motion = AcceleratingBox();
  SensorLog log;
  log.imu = SimulateImu(motion, 0.0, 60.0, 200.0);
  PaperAttitudeOptions options;
  options.use_magnetometer = false;
  options.use_course = false;
  const PaperAttitudeResult gated = PaperAttitudeBaseline(options).Run(log);
  double max_tilt_rad = 0.0;
  for (const AttitudeSample& sample : gated.series.samples()) {
    max_tilt_rad = std::max(max_tilt_rad,
                            TiltErrorRad(sample.ned_from_imu, motion.ned_from_imu(sample.t_log_s)));
  }
  EXPECT_LT(max_tilt_rad, RadFromDeg(0.01));
  EXPECT_GT(gated.report.tilt_rejected_accel_gate, 9000);  // every sample after t = 10 s
  EXPECT_GT(gated.report.tilt_updates, 1500);              // the rest period
  EXPECT_EQ(gated.report.alignment.yaw_source, YawSource::kNone);

  options.accel_gate_m_s2 = 100.0;  // no gate: the pulses pull the tilt towards 22 deg
  const PaperAttitudeResult ungated = PaperAttitudeBaseline(options).Run(log);
  double max_ungated_rad = 0.0;
  for (const AttitudeSample& sample : ungated.series.samples()) {
    max_ungated_rad = std::max(
        max_ungated_rad, TiltErrorRad(sample.ned_from_imu, motion.ned_from_imu(sample.t_log_s)));
  }
  EXPECT_GT(max_ungated_rad, RadFromDeg(5.0));
}

TEST(PaperAttitudeTest, TiltCorrectionBoundsAGyroBiasDrift) {
  // Static level box; the alignment does not remove the 0.5 deg/s x bias.
  const Motion still = testing::StillMotion(Eigen::Quaterniond::Identity());
  ImuErrors errors;
  errors.gyro_bias_in_imu_rad_s = Eigen::Vector3d(RadFromDeg(0.5), 0.0, 0.0);
  SensorLog log;
  log.imu = SimulateImu(still, 0.0, 60.0, 200.0, errors);
  PaperAttitudeOptions options;
  options.estimate_gyro_bias = false;
  options.use_magnetometer = false;
  const PaperAttitudeResult corrected = PaperAttitudeBaseline(options).Run(log);
  // Steady state: the bias times the time constant, 0.5 deg/s * 2 s = 1 deg.
  const double final_tilt_rad =
      TiltErrorRad(corrected.series.samples().back().ned_from_imu, Eigen::Quaterniond::Identity());
  EXPECT_NEAR(DegFromRad(final_tilt_rad), 1.0, 0.02);
  options.accel_gate_m_s2 = 0.0;  // never corrected: 30 deg after a minute
  const PaperAttitudeResult drifting = PaperAttitudeBaseline(options).Run(log);
  EXPECT_NEAR(DegFromRad(TiltErrorRad(drifting.series.samples().back().ned_from_imu,
                                      Eigen::Quaterniond::Identity())),
              30.0, 0.01);
  // With the bias estimated at rest, no drift at all.
  options = PaperAttitudeOptions();
  options.use_magnetometer = false;
  options.accel_gate_m_s2 = 0.0;
  const PaperAttitudeResult estimated = PaperAttitudeBaseline(options).Run(log);
  EXPECT_TRUE(
      estimated.report.gyro_bias_in_imu_rad_s.isApprox(errors.gyro_bias_in_imu_rad_s, 1e-12));
  EXPECT_LT(
      TiltErrorRad(estimated.series.samples().back().ned_from_imu, Eigen::Quaterniond::Identity()),
      1e-9);
}

TEST(PaperAttitudeTest, RotationGateSkipsFastTurns) {
  // Rest 5 s, then the yaw rate ramps up to 30 deg/s within a second and stays: the tilt is not
  // corrected while the rate exceeds the 10 deg/s gate.
  const double rate_rad_s = RadFromDeg(30.0);
  const Motion turn{[=](double t) {
                      const double u = std::clamp(t - 5.0, 0.0, 1.0);
                      const double yaw_rad = rate_rad_s * (0.5 * u * u + std::max(0.0, t - 6.0));
                      return Eigen::Quaterniond(RotZ(yaw_rad));
                    },
                    [=](double t) -> Eigen::Vector3d {
                      return {0.0, 0.0, rate_rad_s * std::clamp(t - 5.0, 0.0, 1.0)};
                    },
                    [](double) -> Eigen::Vector3d { return Eigen::Vector3d::Zero(); }};
  SensorLog log;
  log.imu = SimulateImu(turn, 0.0, 15.0, 200.0);
  PaperAttitudeOptions options;
  options.use_magnetometer = false;
  const PaperAttitudeResult result = PaperAttitudeBaseline(options).Run(log);
  std::int64_t fast_samples = 0;
  for (std::size_t i = 1; i < log.imu.size(); ++i) {
    if (log.imu[i].gyro_in_imu_rad_s.norm() >= options.gyro_gate_rad_s) ++fast_samples;
  }
  EXPECT_GT(fast_samples, 1900);
  EXPECT_EQ(result.report.tilt_rejected_gyro_gate, fast_samples);
  double max_error_rad = 0.0;
  for (const AttitudeSample& sample : result.series.samples()) {
    max_error_rad = std::max(
        max_error_rad, GeodesicAngleRad(sample.ned_from_imu, turn.ned_from_imu(sample.t_log_s)));
  }
  EXPECT_LT(max_error_rad, RadFromDeg(0.01));
}

TEST(PaperAttitudeTest, MagnetometerPullsAWrongYawToTheTruth) {
  // Turning slowly (3 deg/s) with a 15 deg roll; the start yaw is given 20 deg wrong.
  const Motion motion{[](double t) {
                        return Eigen::Quaterniond(
                            NedFromBody({RadFromDeg(100.0 + 3.0 * t), 0.0, RadFromDeg(15.0)}));
                      },
                      [](double) -> Eigen::Vector3d {
                        // Body rate of a yaw rate psi_dot at roll phi: psi_dot (0, sin, cos).
                        return Eigen::Vector3d(0.0, std::sin(RadFromDeg(15.0)),
                                               std::cos(RadFromDeg(15.0))) *
                               RadFromDeg(3.0);
                      },
                      [](double) -> Eigen::Vector3d { return Eigen::Vector3d::Zero(); }};
  SensorLog log;
  log.imu = SimulateImu(motion, 0.0, 80.0, 200.0);
  log.mag = SimulateMag(motion, 0.0, 80.0, 50.0, kFieldInNed);
  PaperAttitudeOptions options;
  options.initial_ned_from_imu =
      Eigen::Quaterniond(NedFromBody({RadFromDeg(120.0), 0.0, RadFromDeg(15.0)}));
  options.alignment.declination_rad = RadFromDeg(2.5);
  const PaperAttitudeResult result = PaperAttitudeBaseline(options).Run(log);
  const AttitudeSample& last = result.series.samples().back();
  // 80 s = 8 time constants: exp(-8) * 20 deg = 0.007 deg.
  EXPECT_LT(std::abs(YawErrorRad(last.ned_from_imu, motion.ned_from_imu(last.t_log_s))),
            RadFromDeg(0.02));
  EXPECT_GT(result.report.mag_updates, 3900);
  // Without the declination the yaw settles 2.5 deg off.
  options.alignment.declination_rad = 0.0;
  const PaperAttitudeResult no_declination = PaperAttitudeBaseline(options).Run(log);
  EXPECT_NEAR(DegFromRad(YawErrorRad(no_declination.series.samples().back().ned_from_imu,
                                     motion.ned_from_imu(last.t_log_s))),
              -2.5, 0.03);
}

TEST(PaperAttitudeTest, CourseCorrectsYawOnlyWhenMoving) {
  const Eigen::Quaterniond truth(NedFromBody({RadFromDeg(75.0), 0.0, 0.0}));
  SensorLog log;
  log.imu = SimulateImu(testing::StillMotion(truth), 0.0, 60.0, 200.0);
  for (int i = 0; i <= 300; ++i) {  // 5 Hz fixes heading 75 deg
    GnssSample fix;
    fix.t_log_s = 0.2 * i;
    fix.fix_type = 3;
    fix.ground_speed_m_s = 5.0;
    fix.course_over_ground_rad = RadFromDeg(75.0);
    log.gnss.push_back(fix);
  }
  PaperAttitudeOptions options;
  options.use_magnetometer = false;
  options.alignment.given_yaw_rad = RadFromDeg(55.0);
  const PaperAttitudeResult moving = PaperAttitudeBaseline(options).Run(log);
  EXPECT_LT(std::abs(YawErrorRad(moving.series.samples().back().ned_from_imu, truth)),
            RadFromDeg(0.01));
  EXPECT_GT(moving.report.course_updates, 290);
  for (GnssSample& fix : log.gnss) fix.ground_speed_m_s = 1.0;  // below the 2 m/s gate
  const PaperAttitudeResult slow = PaperAttitudeBaseline(options).Run(log);
  EXPECT_NEAR(DegFromRad(YawErrorRad(slow.series.samples().back().ned_from_imu, truth)), -20.0,
              1e-6);
  EXPECT_EQ(slow.report.course_updates, 0);
  EXPECT_GT(slow.report.course_rejected_speed, 290);
}

TEST(PaperAttitudeTest, ReportsBadSamplesAndNeedsARestPeriod) {
  SensorLog log;
  log.imu = SimulateImu(testing::StillMotion(Eigen::Quaterniond::Identity()), 0.0, 10.0, 100.0);
  log.imu[50].t_log_s = log.imu[49].t_log_s;                                     // duplicate time
  for (std::size_t i = 600; i < log.imu.size(); ++i) log.imu[i].t_log_s += 3.0;  // a gap
  ImuSample other = log.imu[10];
  other.instance = 1;
  log.imu.push_back(other);
  PaperAttitudeOptions options;
  options.use_magnetometer = false;
  const PaperAttitudeResult result = PaperAttitudeBaseline(options).Run(log);
  EXPECT_EQ(result.report.imu_samples_out_of_order, 1);
  EXPECT_EQ(result.report.imu_samples_other_instance, 1);
  EXPECT_EQ(result.report.gaps, 1);
  EXPECT_FALSE(result.report.warnings.empty());
  EXPECT_TRUE(std::isnan(result.series.samples().front().SigmaInNedRad().x()));

  SensorLog spinning;
  spinning.imu = SimulateImu({[](double t) { return Eigen::Quaterniond(RotZ(t)); },
                              [](double) { return Eigen::Vector3d(0.0, 0.0, 1.0); },
                              [](double) -> Eigen::Vector3d { return Eigen::Vector3d::Zero(); }},
                             0.0, 10.0, 100.0);
  EXPECT_THROW((void)PaperAttitudeBaseline(options).Run(spinning), std::runtime_error);
  EXPECT_THROW((void)PaperAttitudeBaseline(options).Run(SensorLog{}), std::runtime_error);
  options.tilt_time_constant_s = 0.0;
  EXPECT_THROW(PaperAttitudeBaseline{options}, std::invalid_argument);
}

}  // namespace
}  // namespace boresight
