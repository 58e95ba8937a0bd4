// `boresight attitude`: the attitude of the box from its raw log, by the paper's gated
// strapdown (`--method paper`) or the error-state Kalman filter with RTS smoother
// (`--method smoother`, the default). Writes DIR/attitude.csv and prints what was used.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>

#include "apps/command.h"
#include "apps/output_file.h"
#include "calib/estimate/pose_covariance.h"
#include "calib/geometry/angles.h"
#include "calib/imu/attitude_series.h"
#include "calib/imu/filter_smoother.h"
#include "calib/imu/imu_calibration.h"
#include "calib/imu/mag_calibration.h"
#include "calib/imu/paper_attitude.h"
#include "calib/imu/static_detection.h"
#include "calib/time/gps_time.h"
#include "calib/time/log_gps_fit.h"
#include "calib/time/photo_event_association.h"
#include "io/attitude_writer.h"
#include "io/dataflash/dataflash_file.h"
#include "io/exif/read_photo_exif.h"
#include "io/input_error.h"
#include "io/sensor_csv/images_csv.h"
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

// The photos' camera-clock times: from the EXIF of every JPEG/NEF in a folder, or images.csv.
std::vector<PhotoClockTime> ReadPhotoTimes(const std::string& photos_folder,
                                           const std::string& images_csv) {
  std::vector<PhotoClockTime> photos;
  if (!images_csv.empty()) {
    for (const ImageCameraTime& image : ReadImagesCsv(std::filesystem::path(images_csv))) {
      photos.push_back({image.image, image.t_cam.t_cam_s(), 0.0});
    }
  }
  if (!photos_folder.empty()) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(photos_folder)) {
      std::string extension = entry.path().extension().string();
      for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (extension == ".jpg" || extension == ".jpeg" || extension == ".nef") {
        files.push_back(entry.path());
      }
    }
    std::sort(files.begin(), files.end());
    for (const std::filesystem::path& file : files) {
      const PhotoExif exif = ReadPhotoExif(file);
      for (const std::string& w : exif.warnings) std::cerr << "warning: " << w << "\n";
      if (!exif.t_cam_s) {
        std::cerr << "warning: " << file.string() << ": no DateTimeOriginal, photo not timed\n";
        continue;
      }
      // The EXIF time is truncated to its last digit: 1 s without SubSecTimeOriginal.
      const double resolution_s =
          exif.sub_sec_time_original
              ? std::pow(10.0, -static_cast<double>(exif.sub_sec_time_original->size()))
              : 1.0;
      photos.push_back({exif.file_name, *exif.t_cam_s, resolution_s});
    }
  }
  return photos;
}

// The sensor calibration found in the log itself and applied before the attitude methods.
struct LogCalibration {
  std::optional<ImuCalibration> imu;  // accelerometer bias and scale (multi-position)
  std::optional<MagCalibration> mag;  // hard and soft iron (ellipsoid fit)
};

// Multi-position accelerometer calibration from the static poses of the log, when there are
// enough poses in different orientations and they fit well; a magnetometer ellipsoid fit when the
// samples cover enough directions. Prints what was found, and why not when not.
LogCalibration CalibrateFromLog(const SensorLog& log, bool accel, bool mag,
                                double mag_field_gauss) {
  LogCalibration out;
  constexpr double kMaxAccelFitRms_m_s2 = 0.05;  // a worse fit is no multi-position segment
  if (accel) {
    try {
      const StaticDetectionResult statics = DetectStaticIntervals(log.imu);
      const AccelCalibration fit = CalibrateAccelerometer(statics.intervals);
      if (fit.rms_residual_m_s2 > kMaxAccelFitRms_m_s2) {
        throw std::runtime_error("the static poses fit with " +
                                 std::to_string(fit.rms_residual_m_s2) + " m/s^2 rms");
      }
      ImuCalibration calibration;
      calibration.accel_bias_in_imu_m_s2 = fit.bias_in_imu_m_s2;
      calibration.accel_scale = fit.scale;
      out.imu = calibration;
      std::cerr << "accelerometer calibrated from " << statics.intervals.size()
                << " static poses: bias " << fit.bias_in_imu_m_s2.transpose() << " m/s^2, scale "
                << fit.scale.transpose() << ", rms " << fit.rms_residual_m_s2 << " m/s^2\n";
    } catch (const std::exception& e) {
      std::cerr << "accelerometer: not calibrated (" << e.what() << ")\n";
    }
  }
  if (mag && !log.mag.empty()) {
    try {
      const MagCalibration fit = CalibrateMagnetometer(log.mag, mag_field_gauss);
      out.mag = fit;
      std::cerr << "magnetometer calibrated from " << fit.sample_count << " samples: hard iron "
                << fit.offset_in_imu_gauss.transpose() << " gauss, coverage " << fit.coverage
                << ", rms " << fit.rms_residual_gauss << " gauss\n";
    } catch (const std::exception& e) {
      std::cerr << "magnetometer: not calibrated (" << e.what() << ")\n";
    }
  }
  return out;
}

const char* TimeSourceName(PhotoTimeSource source) {
  switch (source) {
    case PhotoTimeSource::kTriggerEvent:
      return "trigger_event";
    case PhotoTimeSource::kCameraClock:
      return "camera_clock";
    case PhotoTimeSource::kNone:
      return "none";
  }
  return "none";
}

// Pairs the photos with the log's camera events, places each exposure in the log clock and takes
// the attitude there; writes exposures.csv and events.csv.
void WriteExposures(const SensorLog& log, const LogGpsFit& clock,
                    const std::vector<PhotoClockTime>& photos, const AttitudeSeries& series,
                    const std::filesystem::path& folder) {
  const std::vector<std::int64_t> events_utc_ns = TriggerTimesUtcNs(clock, log.triggers);
  const PhotoEventAssociation association = AssociatePhotosWithEvents(photos, events_utc_ns);
  for (const std::string& w : association.warnings) std::cerr << "warning: " << w << "\n";
  std::vector<ExposureRow> exposures;
  std::vector<EventRow> events;
  for (size_t i = 0; i < log.triggers.size(); ++i) {
    const TriggerEvent& e = log.triggers[i];
    events.push_back({static_cast<int>(i), e.source, e.sequence, e.t_log_s, events_utc_ns[i], ""});
  }
  int from_clock = 0;
  for (const PhotoAssociation& a : association.photos) {
    ExposureRow row;
    row.image = a.image;
    row.time_source = TimeSourceName(a.source);
    row.event_index = a.event_index;
    row.residual_s = a.residual_s;
    row.t_utc_ns = a.t_utc_ns;
    if (a.event_index >= 0) {
      row.t_log_s = log.triggers[static_cast<size_t>(a.event_index)].t_log_s;
      events[static_cast<size_t>(a.event_index)].paired_image = a.image;
    } else if (a.t_utc_ns) {
      row.t_log_s = LogSFromGpsNs(clock, GpsNsFromUtcNs(*a.t_utc_ns));
      ++from_clock;
    }
    if (row.t_log_s && series.Covers(*row.t_log_s, 0.0)) {
      const AttitudeSample at = series.At(*row.t_log_s);
      row.ned_from_imu = YawPitchRollFromNedFromBody(at.ned_from_imu.toRotationMatrix());
      if (at.attitude_covariance_in_ned_rad2.allFinite() &&
          !at.attitude_covariance_in_ned_rad2.isZero()) {
        row.sigma_yaw_pitch_roll_rad =
            YawPitchRollSigmaRad(at.ned_from_imu, at.attitude_covariance_in_ned_rad2);
      }
    }
    exposures.push_back(row);
  }
  WriteFileAtomically(folder / "exposures.csv",
                      [&](std::ostream& s) { WriteExposuresCsv(s, exposures); });
  WriteFileAtomically(folder / "events.csv", [&](std::ostream& s) { WriteEventsCsv(s, events); });
  std::cout << photos.size() << " photos, " << log.triggers.size()
            << " events: " << association.pairs.size() << " paired (residual RMS "
            << association.residual_s.rms << " s), " << from_clock
            << " timed from their EXIF time alone, " << association.unpaired_event_indices.size()
            << " events without a photo"
            << (association.ambiguous ? " (AMBIGUOUS: nothing paired, see warnings)" : "")
            << "; exposures.csv, events.csv written\n";
}

}  // namespace

int RunAttitude(int argc, char** argv) {
  CLI::App app{"Attitude of the GNSS/IMU box from its raw log.", "boresight attitude"};
  std::string log_path;
  std::string out;
  std::string method = "smoother";
  double declination_deg = 0.0;
  int every = 1;
  std::string photos_folder;
  std::string images_csv;
  std::string imu_calibration = "auto";
  std::string mag_calibration = "auto";
  double mag_field_gauss = 0.48;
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
  app.add_option("--photos", photos_folder,
                 "folder of photos (JPEG/NEF): pair them with the log's camera events and write "
                 "the attitude at each exposure");
  app.add_option("--images", images_csv, "images.csv (image,t_cam) instead of or besides photos");
  app.add_option("--imu-calibration", imu_calibration,
                 "auto: multi-position accelerometer calibration from the log's static poses, "
                 "applied when found; none: off")
      ->check(CLI::IsMember({"auto", "none"}))
      ->capture_default_str();
  app.add_option("--mag-calibration", mag_calibration,
                 "auto: hard/soft-iron ellipsoid fit of the log's magnetometer, applied when the "
                 "samples cover enough directions; none: off")
      ->check(CLI::IsMember({"auto", "none"}))
      ->capture_default_str();
  app.add_option("--mag-field-gauss", mag_field_gauss,
                 "local Earth field strength the magnetometer fit normalises to")
      ->capture_default_str();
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

  const LogCalibration calibration =
      CalibrateFromLog(log, imu_calibration == "auto", mag_calibration == "auto", mag_field_gauss);
  std::vector<AttitudeRow> rows;
  AttitudeSeries series;  // for the exposures: the full-rate series with its covariance
  try {
    if (method == "paper") {
      PaperAttitudeOptions options;
      options.alignment.declination_rad = RadFromDeg(declination_deg);
      options.output_every_n_samples = every;
      options.imu_calibration = calibration.imu;
      options.mag_calibration = calibration.mag;
      const PaperAttitudeResult result = PaperAttitudeBaseline(options).Run(log);
      for (const std::string& w : result.report.warnings) std::cerr << "warning: " << w << "\n";
      std::cerr << "paper baseline: " << result.report.tilt_updates << " tilt updates ("
                << result.report.tilt_rejected_accel_gate << " gated by acceleration, "
                << result.report.tilt_rejected_gyro_gate << " by rotation), "
                << result.report.mag_updates << " magnetometer and " << result.report.course_updates
                << " course updates\n";
      series = result.series;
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
      SensorLog calibrated = log;
      if (calibration.imu) calibrated.imu = ApplyImuCalibration(*calibration.imu, log.imu);
      if (calibration.mag) {
        for (MagSample& m : calibrated.mag) {
          m.mag_in_imu_gauss = ApplyMagCalibration(*calibration.mag, m.mag_in_imu_gauss);
        }
      }
      const AttitudeFilterResult result = SmoothAttitude(calibrated, options);
      for (const std::string& w : result.report.warnings) std::cerr << "warning: " << w << "\n";
      std::cerr << "smoother: " << result.report.epochs << " epochs, levelling "
                << result.report.accel_leveling.used << " used / "
                << result.report.accel_leveling.rejected_dynamic << " dynamic / "
                << result.report.accel_leveling.rejected_gate << " gated, magnetometer "
                << result.report.mag_heading.used << " used / "
                << result.report.mag_heading.rejected_gate << " gated\n";
      for (const AttitudeEstimate& s : result.smoothed) {
        series.Append({s.t_log_s, s.ned_from_imu, s.attitude_covariance_in_ned_rad2,
                       s.gyro_bias_in_imu_rad_s});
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
    WriteFileAtomically(path, [&](std::ostream& s) { WriteAttitudeCsv(s, method, rows); });
    std::cout << rows.size() << " attitudes written to " << path.string() << "\n";
    if (!photos_folder.empty() || !images_csv.empty()) {
      if (!clock) {
        std::cerr << "error: the log has no GPS time, so photos cannot be paired with its events\n";
        return kExitSolveFailed;
      }
      WriteExposures(log, *clock, ReadPhotoTimes(photos_folder, images_csv), series, folder);
    }
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitInputError;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitInternal;
  }
  return kExitOk;
}

}  // namespace boresight::apps
