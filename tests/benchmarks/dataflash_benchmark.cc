// DataFlash decoding speed: a simulated log dominated by 200 Hz IMU records (plus ATT at 10 Hz,
// MAG at 10 Hz and GPS/GPA at 5 Hz), decoded from memory and from a memory-mapped file in the
// page cache. Reported as bytes per second of log.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

#include "calib/imu/sensor_log.h"
#include "io/dataflash/dataflash_binary_reader.h"
#include "io/dataflash/dataflash_file.h"
#include "io/dataflash/dataflash_writer.h"

namespace boresight {
namespace {

SensorLog SimulatedLog(int minutes) {
  SensorLog log;
  const int imu_count = minutes * 60 * 200;
  log.imu.reserve(static_cast<std::size_t>(imu_count));
  for (int k = 0; k < imu_count; ++k) {
    const double t = 10.0 + k * 0.005;
    log.imu.push_back({t, Eigen::Vector3d(0.01 * std::sin(t), 0.02, -0.01 * std::cos(t)),
                       Eigen::Vector3d(0.1, -0.2, -9.81 + 0.01 * std::sin(3.0 * t)), 0});
    if (k % 20 == 0) {
      OnboardAttitudeSample a;
      a.t_log_s = t;
      a.ned_from_imu.yaw_rad = 1.0;
      log.onboard_attitude.push_back(a);
      log.mag.push_back({t, Eigen::Vector3d(0.2, -0.05, 0.43), 0});
    }
    if (k % 40 == 0) {
      GnssSample g;
      g.t_log_s = t;
      g.gps_week = 2300;
      g.gps_tow_s = 345600.0 + k * 0.005;
      g.fix_type = 3;
      g.num_satellites = 12;
      g.hdop = 0.9;
      g.lat_deg = 47.3769;
      g.lon_deg = 8.5417;
      g.h_msl_m = 408.0;
      g.h_ellipsoid_m = 455.5;
      g.h_sigma_m = 0.8;
      g.v_sigma_m = 1.2;
      log.gnss.push_back(g);
    }
  }
  return log;
}

const std::vector<std::uint8_t>& LogBytes(int minutes) {
  static std::vector<std::uint8_t> bytes;
  static int made_for = -1;
  if (made_for != minutes) {
    bytes = WriteDataflashBytes(SimulatedLog(minutes));
    made_for = minutes;
  }
  return bytes;
}

void BM_DecodeDataflashFromMemory(benchmark::State& state) {
  const std::vector<std::uint8_t>& bytes = LogBytes(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    SensorLog log = ReadDataflashBinary(bytes, "simulated.bin");
    benchmark::DoNotOptimize(log.imu.data());
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
  state.counters["log_MB"] = static_cast<double>(bytes.size()) / 1e6;
}
BENCHMARK(BM_DecodeDataflashFromMemory)
    ->Arg(10)
    ->Arg(60)
    ->ArgName("minutes")
    ->Unit(benchmark::kMillisecond);

void BM_DecodeDataflashFile(benchmark::State& state) {
  const std::vector<std::uint8_t>& bytes = LogBytes(static_cast<int>(state.range(0)));
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "boresight_dataflash_benchmark.bin";
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  }
  for (auto _ : state) {
    SensorLog log = ReadDataflashFile(path);
    benchmark::DoNotOptimize(log.imu.data());
  }
  std::filesystem::remove(path);
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
}
BENCHMARK(BM_DecodeDataflashFile)->Arg(60)->ArgName("minutes")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace boresight

BENCHMARK_MAIN();
