// The paper's gated strapdown against the Kalman filter + RTS smoother on the same simulated
// 600 s of MPU-6000 data (static start, turns, coning, accelerating bursts, tilted poses; gyro
// bias 0.5 deg/s and accelerometer bias 50 mg): the smoother must be clearly better.
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "calib/geometry/angles.h"
#include "calib/geometry/rotation.h"
#include "calib/imu/filter_smoother.h"
#include "calib/imu/imu_calibration.h"
#include "calib/imu/paper_attitude.h"
#include "filter_simulator.h"

namespace boresight {
namespace {

struct AxisRms {
  double tilt_deg = 0.0;  // RMS over roll and pitch errors
  double yaw_deg = 0.0;
};

// RMS errors from t_from_s on, against the truth at the same IMU sample.
template <typename Estimates, typename Attitude>
AxisRms RmsErrors(const Estimates& estimates, Attitude attitude_of,
                  const filter_sim::SimulatedRun& run, double rate_hz, double t_from_s) {
  double tilt = 0.0;
  double yaw = 0.0;
  int n = 0;
  for (const auto& e : estimates) {
    if (e.t_log_s < t_from_s) continue;
    const auto i = static_cast<std::size_t>(std::lround(e.t_log_s * rate_hz));
    if (i >= run.ned_from_imu.size()) continue;
    const YawPitchRoll est = YawPitchRollFromNedFromBody(attitude_of(e).toRotationMatrix());
    const YawPitchRoll tru = YawPitchRollFromNedFromBody(run.ned_from_imu[i].toRotationMatrix());
    const double roll = DegFromRad(WrapToPiRad(est.roll_rad - tru.roll_rad));
    const double pitch = DegFromRad(est.pitch_rad - tru.pitch_rad);
    const double dyaw = DegFromRad(WrapToPiRad(est.yaw_rad - tru.yaw_rad));
    tilt += 0.5 * (roll * roll + pitch * pitch);
    yaw += dyaw * dyaw;
    ++n;
  }
  return {std::sqrt(tilt / n), std::sqrt(yaw / n)};
}

TEST(MethodComparisonTest, SmootherIsClearlyBetterThanThePaperBaseline) {
  const filter_sim::SensorSettings settings = filter_sim::BiasedMpu6000(11);
  const filter_sim::SimulatedRun run = filter_sim::Simulate(filter_sim::MixedMotion(), settings);

  PaperAttitudeOptions paper_options;
  paper_options.alignment.declination_rad = settings.declination_rad;
  const PaperAttitudeResult paper = PaperAttitudeBaseline(paper_options).Run(run.log);
  const AttitudeFilterResult smoother = SmoothAttitude(run.log, filter_sim::OptionsFor(settings));

  const double t_from_s = 50.0;  // both past their start-up
  const AxisRms paper_rms = RmsErrors(
      paper.series.samples(), [](const AttitudeSample& s) { return s.ned_from_imu; }, run,
      settings.imu_rate_hz, t_from_s);
  const AxisRms smoother_rms = RmsErrors(
      smoother.smoothed, [](const AttitudeEstimate& s) { return s.ned_from_imu; }, run,
      settings.imu_rate_hz, t_from_s);
  std::cout << "paper baseline: RMS tilt " << paper_rms.tilt_deg << " deg, yaw "
            << paper_rms.yaw_deg << " deg; smoother: RMS tilt " << smoother_rms.tilt_deg
            << " deg, yaw " << smoother_rms.yaw_deg << " deg; tilt ratio "
            << paper_rms.tilt_deg / smoother_rms.tilt_deg << ", yaw ratio "
            << paper_rms.yaw_deg / smoother_rms.yaw_deg << "\n";
  EXPECT_LT(smoother_rms.tilt_deg, 0.5 * paper_rms.tilt_deg);
  EXPECT_LT(smoother_rms.yaw_deg, 0.5 * paper_rms.yaw_deg);
  EXPECT_LT(smoother_rms.tilt_deg, 0.1);

  // Even when the baseline is handed the true accelerometer bias (a perfect multi-position
  // calibration), the smoother stays clearly better: the gates pass motion the baseline cannot
  // model, and it has no bias drift in its state.
  PaperAttitudeOptions calibrated_options = paper_options;
  ImuCalibration calibration;
  calibration.accel_bias_in_imu_m_s2 = settings.accel_bias_in_imu_m_s2;
  calibrated_options.imu_calibration = calibration;
  const PaperAttitudeResult calibrated = PaperAttitudeBaseline(calibrated_options).Run(run.log);
  const AxisRms calibrated_rms = RmsErrors(
      calibrated.series.samples(), [](const AttitudeSample& s) { return s.ned_from_imu; }, run,
      settings.imu_rate_hz, t_from_s);
  std::cout << "paper baseline with the true accelerometer bias: RMS tilt "
            << calibrated_rms.tilt_deg << " deg, yaw " << calibrated_rms.yaw_deg
            << " deg; tilt ratio " << calibrated_rms.tilt_deg / smoother_rms.tilt_deg
            << ", yaw ratio " << calibrated_rms.yaw_deg / smoother_rms.yaw_deg << "\n";
  EXPECT_LT(calibrated_rms.tilt_deg, paper_rms.tilt_deg);  // the calibration matters
  EXPECT_LT(smoother_rms.tilt_deg, 0.5 * calibrated_rms.tilt_deg);
}

}  // namespace
}  // namespace boresight
