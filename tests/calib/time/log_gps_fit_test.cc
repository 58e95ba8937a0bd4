#include "calib/time/log_gps_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "calib/time/civil_time.h"
#include "calib/time/gps_time.h"

namespace boresight {
namespace {

// Truth of the synthetic logs: GPS time of the log's zero, and the log clock 35 ppm slow.
const std::int64_t kGpsAtLogZeroNs =
    GpsNsFromUtcNs(NsFromCivil({2023, 6, 15, 9, 30, 0, 0})) + 123'456'789;
constexpr double kDriftPpm = 35.0;

std::int64_t TrueGpsNs(double t_log_s) {
  return kGpsAtLogZeroNs + std::llround(t_log_s * (1.0 + kDriftPpm * 1e-6) * 1e9);
}

GnssSample SampleAt(std::int64_t t_gps_ns, double t_log_s) {
  const GpsWeekTow week_tow = WeekTowFromGpsNs(t_gps_ns);
  GnssSample sample;
  sample.t_log_s = t_log_s;
  sample.gps_week = week_tow.week;
  sample.gps_tow_s = week_tow.tow_s;
  sample.fix_type = 3;
  return sample;
}

// 5 Hz fixes over 30 minutes; each message arrives 40 ms + an exponential delay (mean 20 ms)
// after the fix; the fix time is whole milliseconds (as ArduPilot's GMS).
struct SyntheticLog {
  std::vector<GnssSample> samples;
  std::vector<int> wild_indices;
};

SyntheticLog MakeArrivalLog() {
  SyntheticLog log;
  std::mt19937 rng(42);
  std::exponential_distribution<double> delay(1.0 / 0.020);
  for (int k = 0; k < 10; ++k) {  // before lock: week 0
    GnssSample sample;
    sample.t_log_s = 5.0 + 0.2 * k;
    sample.gps_week = 0;
    log.samples.push_back(sample);
  }
  for (int k = 0; k < 9000; ++k) {
    const double t_fix_log_s = 10.0 + 0.2 * k;
    const std::int64_t t_gps_ns = TrueGpsNs(t_fix_log_s) / 1'000'000 * 1'000'000;
    const double t_arrival_s = t_fix_log_s + 0.040 + delay(rng);
    GnssSample sample = SampleAt(t_gps_ns, t_arrival_s);
    if (k % 1500 == 700) {  // wild values: 0.8 s off
      sample.gps_tow_s += 0.8;
      log.wild_indices.push_back(static_cast<int>(log.samples.size()));
    }
    if (k == 3000 || k == 6000) {  // week rollover handled late: the old week with a new tow
      sample.gps_week -= 1;
      log.wild_indices.push_back(static_cast<int>(log.samples.size()));
    }
    log.samples.push_back(sample);
  }
  return log;
}

TEST(LogGpsFitTest, ArrivalTimesFollowTheLowerEnvelope) {
  SyntheticLog log = MakeArrivalLog();
  log.samples[20].t_log_s = std::numeric_limits<double>::quiet_NaN();
  log.samples[21].gps_tow_s = 700'000.0;
  const LogGpsFit fit = FitLogToGps(log.samples);

  EXPECT_EQ(fit.num_samples, 9010);
  EXPECT_EQ(fit.num_without_gps_time, 10);
  EXPECT_EQ(fit.invalid_indices, (std::vector<int>{20, 21}));
  for (int index : log.wild_indices) {
    EXPECT_TRUE(std::find(fit.rejected_indices.begin(), fit.rejected_indices.end(), index) !=
                fit.rejected_indices.end())
        << index;
  }
  // Late messages in the exponential tail are rejected too, but only a few per cent.
  EXPECT_LT(fit.rejected_indices.size(), 9000u * 3 / 100);
  EXPECT_EQ(fit.num_used + static_cast<int>(fit.rejected_indices.size()) + 2, 9000);
  EXPECT_TRUE(fit.drift_fitted);
  EXPECT_NEAR(fit.drift_ppm, kDriftPpm, 5.0 * fit.drift_sigma_ppm);
  EXPECT_LT(fit.drift_sigma_ppm, 0.5);

  // The envelope is the 5 % fastest arrivals: 40 ms + the 5th percentile of the exponential
  // delay, 20 ms * -ln(0.95) = 1.03 ms. A log time maps to the fix made that much earlier.
  const double envelope_latency_s = 0.040 + 0.020 * -std::log(0.95);
  for (double t_log_s : {20.0, 900.0, 1800.0}) {
    const double error_s =
        static_cast<double>(GpsNsFromLogS(fit, t_log_s) - TrueGpsNs(t_log_s - envelope_latency_s)) *
        1e-9;
    EXPECT_NEAR(error_s, 0.0, 1.5e-3) << t_log_s;  // ms-quantised fix times, 1.0 ms steps
  }
  // Latency behind the envelope: median of the exponential minus its 5th percentile.
  EXPECT_NEAR(fit.latency_median_s, 0.020 * (std::log(2.0) + std::log(0.95)), 1.5e-3);
  EXPECT_GT(fit.latency_max_s, fit.latency_p95_s);
  EXPECT_GT(fit.envelope_shift_s, 0.0);
  EXPECT_FALSE(fit.warnings.empty());
}

TEST(LogGpsFitTest, SampleTimesUseTheCentralLine) {
  std::mt19937 rng(3);
  std::normal_distribution<double> jitter(0.0, 0.5e-3);
  std::vector<GnssSample> samples;
  for (int k = 0; k < 3600; ++k) {
    const double t_log_s = 100.0 + 1.0 * k;
    samples.push_back(SampleAt(TrueGpsNs(t_log_s), t_log_s + jitter(rng)));
  }
  LogGpsFitOptions options;
  options.time_tag = GnssTimeTag::kSampleTime;
  const LogGpsFit fit = FitLogToGps(samples, options);
  EXPECT_EQ(fit.envelope_shift_s, 0.0);
  EXPECT_NEAR(fit.drift_ppm, kDriftPpm, 4.0 * fit.drift_sigma_ppm);
  EXPECT_LT(fit.drift_sigma_ppm, 0.02);
  EXPECT_NEAR(fit.residual_s.sigma_from_mad, 0.5e-3, 0.05e-3);
  for (double t_log_s : {100.0, 1900.0, 3700.0}) {
    EXPECT_NEAR(static_cast<double>(GpsNsFromLogS(fit, t_log_s) - TrueGpsNs(t_log_s)) * 1e-9, 0.0,
                5e-5);
    // Inverse mapping.
    EXPECT_NEAR(LogSFromGpsNs(fit, GpsNsFromLogS(fit, t_log_s)), t_log_s, 1e-8);
  }
}

TEST(LogGpsFitTest, UtcFollowsTheLeapSecondTable) {
  std::vector<GnssSample> samples;
  for (int k = 0; k < 300; ++k) samples.push_back(SampleAt(TrueGpsNs(k), k));
  LogGpsFitOptions options;
  options.time_tag = GnssTimeTag::kSampleTime;
  const LogGpsFit fit = FitLogToGps(samples, options);
  // Exact data: the mapping reproduces each sample; UTC is 18 s behind GPS in 2023.
  EXPECT_EQ(GpsNsFromLogS(fit, 150.0), TrueGpsNs(150.0));
  EXPECT_EQ(UtcNsFromLogS(fit, 0.0), TrueGpsNs(0.0) + kGpsEpochUtcNs - 18 * kNsPerSecond);
  const CivilDateTime utc = CivilFromNs(UtcNsFromLogS(fit, 0.0));
  EXPECT_EQ(utc.hour, 9);
  EXPECT_EQ(utc.minute, 30);  // the truth was built from 09:30:00.123456789 UTC
  EXPECT_EQ(utc.second, 0);
  EXPECT_EQ(utc.nanosecond, 123'456'789);
  std::vector<TriggerEvent> triggers(2);
  triggers[0].t_log_s = 10.0;
  triggers[1].t_log_s = 20.5;
  const std::vector<std::int64_t> t_utc_ns = TriggerTimesUtcNs(fit, triggers);
  ASSERT_EQ(t_utc_ns.size(), 2u);
  EXPECT_EQ(t_utc_ns[1] - t_utc_ns[0], std::llround(10.5 * (1.0 + kDriftPpm * 1e-6) * 1e9));
}

TEST(LogGpsFitTest, ShortLogsAndSingleSamplesHoldTheDriftAtZero) {
  std::vector<GnssSample> samples;
  for (int k = 0; k < 30; ++k) samples.push_back(SampleAt(TrueGpsNs(k), k));
  LogGpsFitOptions options;
  options.time_tag = GnssTimeTag::kSampleTime;
  const LogGpsFit short_fit = FitLogToGps(samples, options);
  EXPECT_FALSE(short_fit.drift_fitted);
  EXPECT_EQ(short_fit.drift_ppm, 0.0);
  ASSERT_EQ(short_fit.warnings.size(), 1u);
  EXPECT_NE(short_fit.warnings[0].find("drift held at 0"), std::string::npos);
  // The offset is the median sample's (35 ppm over 15 s = 0.5 ms from the ends).
  EXPECT_NEAR(static_cast<double>(GpsNsFromLogS(short_fit, 14.5) - TrueGpsNs(14.5)) * 1e-9, 0.0,
              1e-6);

  const std::vector<GnssSample> one = {SampleAt(TrueGpsNs(7.0), 7.0)};
  const LogGpsFit single = FitLogToGps(one, options);
  EXPECT_FALSE(single.drift_fitted);
  EXPECT_EQ(single.num_used, 1);
  EXPECT_EQ(GpsNsFromLogS(single, 7.0), TrueGpsNs(7.0));
}

TEST(LogGpsFitTest, NoGpsTimeIsAnError) {
  std::vector<GnssSample> samples(5);  // gps_week = -1
  samples[2].gps_week = 0;
  try {
    FitLogToGps(samples);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("5 without GPS time"), std::string::npos)
        << error.what();
  }
  EXPECT_THROW(FitLogToGps(std::vector<GnssSample>{}), std::invalid_argument);
  LogGpsFitOptions bad;
  bad.envelope_quantile = 0.7;
  EXPECT_THROW(FitLogToGps(samples, bad), std::invalid_argument);
}

}  // namespace
}  // namespace boresight
