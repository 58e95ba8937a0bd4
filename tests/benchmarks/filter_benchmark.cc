// Throughput of the attitude filter and smoother (SmoothAttitude): one hour of simulated 200 Hz
// MPU-6000 data (720 001 IMU samples, 20 Hz magnetometer, and 5 Hz GNSS in the GNSS variant) with
// slow rotations about all axes. The simulation is outside the timed loop. Reports
// items_per_second = IMU samples per second through inputs, alignment, forward filter, RTS pass
// and output at every IMU sample.
#include <benchmark/benchmark.h>

#include "../calib/imu/filter_simulator.h"
#include "calib/imu/filter_smoother.h"

namespace boresight {
namespace {

const filter_sim::SimulatedRun& OneHour(bool gnss) {
  static const filter_sim::SimulatedRun* runs[2] = {nullptr, nullptr};
  if (runs[gnss] == nullptr) {
    filter_sim::Motion m;
    m.yaw = {filter_sim::Sine(20, 3600, RadFromDeg(90.0), 0.003)};
    m.roll = {filter_sim::Sine(20, 3600, RadFromDeg(15.0), 0.05)};
    m.pitch = {filter_sim::Sine(20, 3600, RadFromDeg(10.0), 0.037)};
    m.north = {filter_sim::Sine(20, 3600, 20.0, 0.01)};
    filter_sim::SensorSettings s;
    s.duration_s = 3600.0;
    s.gyro_bias_in_imu_rad_s = RadFromDeg(0.5) * Eigen::Vector3d(1.0, -1.0, 1.0);
    s.accel_bias_in_imu_m_s2 = 0.49 * Eigen::Vector3d(1.0, -1.0, 1.0);
    s.gnss_rate_hz = gnss ? 5.0 : 0.0;
    runs[gnss] = new filter_sim::SimulatedRun(filter_sim::Simulate(m, s));
  }
  return *runs[gnss];
}

void BM_SmoothOneHour(benchmark::State& state) {
  const bool gnss = state.range(0) != 0;
  const filter_sim::SimulatedRun& run = OneHour(gnss);
  AttitudeFilterOptions options;
  options.use_gnss = gnss;
  options.output_every_n_imu_samples = static_cast<int>(state.range(1));
  for (auto _ : state) {
    AttitudeFilterResult result = SmoothAttitude(run.log, options);
    benchmark::DoNotOptimize(result.smoothed.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(run.log.imu.size()));
}

// {gnss, output every n-th sample}: attitude only (9 states) and with GNSS (15 states).
BENCHMARK(BM_SmoothOneHour)
    ->Args({0, 1})
    ->Args({0, 10})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace
}  // namespace boresight

BENCHMARK_MAIN();
