// End-to-end tests of the attitude filter and smoother on simulated streams with known attitude:
// static periods, constant rates, coning, tilted static poses and accelerating periods, with
// gyro bias 0.5 deg/s, accelerometer bias 50 mg and MPU-6000 noise.
#include "calib/imu/filter_smoother.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "calib/geometry/angles.h"
#include "calib/geometry/rotation.h"
#include "filter_simulator.h"

namespace boresight {
namespace {

using filter_sim::BiasedMpu6000;
using filter_sim::MixedMotion;
using filter_sim::Motion;
using filter_sim::Offset;
using filter_sim::OptionsFor;
using filter_sim::Rate;
using filter_sim::SensorSettings;
using filter_sim::Sine;

struct ErrorSummary {
  double max_tilt_deg = 0.0;  // max |roll error|, |pitch error|
  double rms_attitude_deg = 0.0;
  double mean_nees = 0.0;
};

// Errors at the epochs (t >= t_from_s) against the truth at the same IMU sample times.
ErrorSummary Summarise(const std::vector<AttitudeEstimate>& estimates,
                       const filter_sim::SimulatedRun& run, double rate_hz, double t_from_s) {
  ErrorSummary out;
  double sum_sq = 0.0;
  double sum_nees = 0.0;
  int n = 0;
  for (const AttitudeEstimate& e : estimates) {
    if (e.t_log_s < t_from_s) continue;
    const auto i = static_cast<std::size_t>(std::lround(e.t_log_s * rate_hz));
    const YawPitchRoll est = YawPitchRollFromNedFromBody(e.ned_from_imu.toRotationMatrix());
    const YawPitchRoll tru = YawPitchRollFromNedFromBody(run.ned_from_imu[i].toRotationMatrix());
    out.max_tilt_deg =
        std::max({out.max_tilt_deg, std::abs(DegFromRad(WrapToPiRad(est.roll_rad - tru.roll_rad))),
                  std::abs(DegFromRad(est.pitch_rad - tru.pitch_rad))});
    const Eigen::Vector3d err = filter_sim::AttitudeErrorInNed(e.ned_from_imu, run.ned_from_imu[i]);
    sum_sq += err.squaredNorm();
    sum_nees += err.dot(e.attitude_covariance_in_ned_rad2.ldlt().solve(err));
    ++n;
  }
  out.rms_attitude_deg = DegFromRad(std::sqrt(sum_sq / n));
  out.mean_nees = sum_nees / n;
  return out;
}

class AttitudeOnlySmootherTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    settings_ = new SensorSettings(BiasedMpu6000(11));
    run_ = new filter_sim::SimulatedRun(filter_sim::Simulate(MixedMotion(), *settings_));
    result_ = new AttitudeFilterResult(SmoothAttitude(run_->log, OptionsFor(*settings_)));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete run_;
    delete settings_;
  }
  static SensorSettings* settings_;
  static filter_sim::SimulatedRun* run_;
  static AttitudeFilterResult* result_;
};
SensorSettings* AttitudeOnlySmootherTest::settings_ = nullptr;
filter_sim::SimulatedRun* AttitudeOnlySmootherTest::run_ = nullptr;
AttitudeFilterResult* AttitudeOnlySmootherTest::result_ = nullptr;

TEST_F(AttitudeOnlySmootherTest, ReportsWhatItUsed) {
  const FilterReport& r = result_->report;
  EXPECT_EQ(r.state_size, 9);
  EXPECT_TRUE(r.alignment_static);
  EXPECT_TRUE(r.yaw_from_magnetometer);
  EXPECT_EQ(r.imu.used, static_cast<std::int64_t>(run_->log.imu.size()));
  EXPECT_EQ(r.imu.rejected, 0);
  EXPECT_EQ(r.mag.used, static_cast<std::int64_t>(run_->log.mag.size()));
  // Every magnetometer sample is accounted for.
  EXPECT_EQ(r.mag_heading.used + r.mag_heading.rejected_gate + r.mag_heading.skipped, r.mag.used);
  EXPECT_EQ(static_cast<std::int64_t>(result_->smoothed.size()), r.imu.used);
  std::printf("epochs %lld, leveling used %lld gated %lld dynamic %lld, mag used %lld gated %lld\n",
              static_cast<long long>(r.epochs), static_cast<long long>(r.accel_leveling.used),
              static_cast<long long>(r.accel_leveling.rejected_gate),
              static_cast<long long>(r.accel_leveling.rejected_dynamic),
              static_cast<long long>(r.mag_heading.used),
              static_cast<long long>(r.mag_heading.rejected_gate));
}

// Start-up: until the first rotations separate the tilt from the horizontal accelerometer bias
// (50 mg is 2.9 deg of tilt), the linearisation of the first tens of seconds limits the smoother;
// the accuracy bounds below apply from kConvergedS on (the whole-run figures are printed).
constexpr double kConvergedS = 50.0;

TEST_F(AttitudeOnlySmootherTest, SmootherRecoversRollAndPitch) {
  const ErrorSummary all = Summarise(result_->smoothed, *run_, 200.0, 0.0);
  const ErrorSummary converged = Summarise(result_->smoothed, *run_, 200.0, kConvergedS);
  std::printf(
      "smoothed, every IMU sample: whole run max tilt %.4f deg; from %.0f s max tilt "
      "%.4f deg, rms %.4f deg\n",
      all.max_tilt_deg, kConvergedS, converged.max_tilt_deg, converged.rms_attitude_deg);
  EXPECT_LT(converged.max_tilt_deg, 0.1);
}

TEST_F(AttitudeOnlySmootherTest, SmootherIsBetterThanTheForwardFilter) {
  for (double t_from_s : {0.0, kConvergedS}) {
    const ErrorSummary smoothed = Summarise(result_->smoothed_epochs, *run_, 200.0, t_from_s);
    const ErrorSummary forward = Summarise(result_->forward_epochs, *run_, 200.0, t_from_s);
    std::printf("from %.0f s: rms smoothed %.4f deg, forward %.4f deg\n", t_from_s,
                smoothed.rms_attitude_deg, forward.rms_attitude_deg);
    EXPECT_LT(smoothed.rms_attitude_deg, 0.7 * forward.rms_attitude_deg) << t_from_s;
    EXPECT_LT(smoothed.max_tilt_deg, forward.max_tilt_deg) << t_from_s;
  }
}

TEST_F(AttitudeOnlySmootherTest, SmootherRecoversTheBiases) {
  // The simulated biases wander with the MPU-6000 random walk; the tolerance is on the error
  // against the wandering truth at every epoch from kConvergedS on.
  double max_gyro_err = 0.0;
  double max_accel_err = 0.0;
  for (const AttitudeEstimate& e : result_->smoothed_epochs) {
    if (e.t_log_s < kConvergedS) continue;
    const auto i = static_cast<std::size_t>(std::lround(e.t_log_s * 200.0));
    max_gyro_err = std::max(
        max_gyro_err,
        (e.gyro_bias_in_imu_rad_s - run_->gyro_bias_in_imu_rad_s[i]).cwiseAbs().maxCoeff());
    max_accel_err = std::max(
        max_accel_err,
        (e.accel_bias_in_imu_m_s2 - run_->accel_bias_in_imu_m_s2[i]).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(DegFromRad(max_gyro_err), 0.02);  // of a 0.5 deg/s bias
  EXPECT_LT(max_accel_err, 0.02);             // m/s^2, of a 0.49 m/s^2 (50 mg) bias
}

// Mean NEES of the 3-D attitude error over the run from kConvergedS; 3 for a consistent
// estimator. Neighbouring epochs are strongly correlated, so the band is wide.
void ExpectConsistent(const ErrorSummary& e) {
  EXPECT_GT(e.mean_nees, 1.5);
  EXPECT_LT(e.mean_nees, 5.0);
}

TEST_F(AttitudeOnlySmootherTest, NormalisedErrorsAreConsistentWithTheCovariance) {
  const ErrorSummary e = Summarise(result_->smoothed_epochs, *run_, 200.0, kConvergedS);
  std::printf("mean NEES from %.0f s: %.2f\n", kConvergedS, e.mean_nees);
  ExpectConsistent(e);
}

TEST(AttitudeSmootherSeedsTest, AnotherNoiseRealisationMeetsTheSameBounds) {
  const SensorSettings s = BiasedMpu6000(12);
  const filter_sim::SimulatedRun run = filter_sim::Simulate(MixedMotion(), s);
  const AttitudeFilterResult r = SmoothAttitude(run.log, OptionsFor(s));
  const ErrorSummary all = Summarise(r.smoothed_epochs, run, 200.0, 0.0);
  const ErrorSummary e = Summarise(r.smoothed_epochs, run, 200.0, kConvergedS);
  std::printf(
      "seed 12: whole run max tilt %.4f deg; from %.0f s max tilt %.4f deg, rms %.4f deg, "
      "mean NEES %.2f\n",
      all.max_tilt_deg, kConvergedS, e.max_tilt_deg, e.rms_attitude_deg, e.mean_nees);
  EXPECT_LT(e.max_tilt_deg, 0.1);
  ExpectConsistent(e);
}

}  // namespace
}  // namespace boresight
