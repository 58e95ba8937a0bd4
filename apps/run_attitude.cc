// `boresight attitude`: the attitude of the box from its raw log, by the paper's gated
// strapdown (`--method paper`) or the error-state Kalman filter with RTS smoother
// (`--method smoother`, the default). Writes DIR/attitude.csv and prints what was used.
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>

#include "apps/command.h"
#include "calib/estimate/pose_covariance.h"
#include "calib/geometry/angles.h"
#include "calib/imu/filter_smoother.h"
#include "calib/imu/paper_attitude.h"
#include "calib/time/log_gps_fit.h"
#include "io/attitude_writer.h"
#include "io/dataflash/dataflash_file.h"
#include "io/input_error.h"
#include "io/sensor_csv/sensor_csv_folder.h"
#include "io/ulog/ulog_reader.h"

namespace boresight::apps {
namespace {

// Reads a DataFlash .bin/.log, a PX4 .ulg or a folder of generic sensor CSVs.
SensorLog ReadLog(const std::filesystem::path& path) {
  if (std::filesystem::is_directory(path)) return ReadSensorCsvFolder(path);
  if (path.extension() == ".ulg") return ReadUlogFile(path).sensors;
  return ReadDataflashFile(path);
}

void PrintReadReport(const ReadReport& report, std::ostream& out) {
  out << "read " << report.source << ": " << report.records_read << " records";
  if (report.bytes_skipped > 0) out << ", " << report.bytes_skipped << " bytes skipped";
  if (report.bad_records > 0) out << ", " << report.bad_records << " bad records";
  if (report.truncated_tail) out << ", truncated at offset " << report.truncated_tail_offset;
  out << "\n";
  for (const std::string& w : report.warnings) out << "warning: " << w << "\n";
}

}  // namespace

int RunAttitude(int argc, char** argv) {
  CLI::App app{"Attitude of the GNSS/IMU box from its raw log.", "boresight attitude"};
  std::string log_path;
  std::string out;
  std::string method = "smoother";
  double declination_deg = 0.0;
  int every = 1;
  app.add_option("--log,--apm", log_path,
                 "DataFlash .bin/.log, PX4 .ulg, or a folder with imu.csv, mag.csv, gnss.csv")
      ->required();
  app.add_option("--out", out, "output folder")->required();
  app.add_option("--method", method, "paper (gated strapdown) or smoother (Kalman + RTS)")
      ->check(CLI::IsMember({"paper", "smoother"}))
      ->capture_default_str();
  app.add_option("--declination-deg", declination_deg,
                 "magnetic declination, degrees east (true = magnetic + declination)")
      ->capture_default_str();
  app.add_option("--every", every, "write every n-th IMU epoch")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  if (every < 1) {
    std::cerr << "error: --every must be at least 1\n";
    return kExitUsage;
  }
  SensorLog log;
  try {
    log = ReadLog(log_path);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitInputError;
  }
  PrintReadReport(log.report, std::cerr);
  std::cerr << log.imu.size() << " IMU, " << log.mag.size() << " magnetometer, " << log.gnss.size()
            << " GNSS samples, " << log.triggers.size() << " camera events\n";

  // Log clock -> UTC, when the log has GPS time.
  std::optional<LogGpsFit> clock;
  try {
    clock = FitLogToGps(log.gnss);
    std::cerr << "log clock tied to GPS time: " << clock->num_used << " fixes, drift "
              << clock->drift_ppm << " ppm\n";
  } catch (const std::invalid_argument& e) {
    std::cerr << "note: no UTC time in the output (" << e.what() << ")\n";
  }

  std::vector<AttitudeRow> rows;
  try {
    if (method == "paper") {
      PaperAttitudeOptions options;
      options.alignment.declination_rad = RadFromDeg(declination_deg);
      options.output_every_n_samples = every;
      const PaperAttitudeResult result = PaperAttitudeBaseline(options).Run(log);
      for (const std::string& w : result.report.warnings) std::cerr << "warning: " << w << "\n";
      std::cerr << "paper baseline: " << result.report.tilt_updates << " tilt updates ("
                << result.report.tilt_rejected_accel_gate << " gated by acceleration, "
                << result.report.tilt_rejected_gyro_gate << " by rotation), "
                << result.report.mag_updates << " magnetometer and " << result.report.course_updates
                << " course updates\n";
      for (const AttitudeSample& s : result.series.samples()) {
        AttitudeRow row;
        row.t_log_s = s.t_log_s;
        row.ned_from_imu = YawPitchRollFromNedFromBody(s.ned_from_imu.toRotationMatrix());
        row.gyro_bias_in_imu_rad_s = s.gyro_bias_in_imu_rad_s;
        rows.push_back(row);  // the baseline gives no sigma
      }
    } else {
      AttitudeFilterOptions options;
      options.magnetic_declination_rad = RadFromDeg(declination_deg);
      options.output_every_n_imu_samples = every;
      const AttitudeFilterResult result = SmoothAttitude(log, options);
      for (const std::string& w : result.report.warnings) std::cerr << "warning: " << w << "\n";
      std::cerr << "smoother: " << result.report.epochs << " epochs, levelling "
                << result.report.accel_leveling.used << " used / "
                << result.report.accel_leveling.rejected_dynamic << " dynamic / "
                << result.report.accel_leveling.rejected_gate << " gated, magnetometer "
                << result.report.mag_heading.used << " used / "
                << result.report.mag_heading.rejected_gate << " gated\n";
      for (const AttitudeEstimate& s : result.smoothed) {
        AttitudeRow row;
        row.t_log_s = s.t_log_s;
        row.ned_from_imu = YawPitchRollFromNedFromBody(s.ned_from_imu.toRotationMatrix());
        row.sigma_yaw_pitch_roll_rad =
            YawPitchRollSigmaRad(s.ned_from_imu, s.attitude_covariance_in_ned_rad2);
        row.gyro_bias_in_imu_rad_s = s.gyro_bias_in_imu_rad_s;
        rows.push_back(row);
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "error: " << method << ": " << e.what() << "\n";
    return kExitSolveFailed;
  }
  if (clock) {
    for (AttitudeRow& row : rows) row.t_utc_ns = UtcNsFromLogS(*clock, row.t_log_s);
  }
  try {
    const std::filesystem::path folder(out);
    std::filesystem::create_directories(folder);
    const std::filesystem::path path = folder / "attitude.csv";
    std::ofstream file(path.string() + ".partial");
    WriteAttitudeCsv(file, method, rows);
    file.close();
    std::filesystem::rename(path.string() + ".partial", path);
    std::cout << rows.size() << " attitudes written to " << path.string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitInternal;
  }
  return kExitOk;
}

}  // namespace boresight::apps
