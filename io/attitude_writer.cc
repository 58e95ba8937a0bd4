#include "io/attitude_writer.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "calib/geometry/angles.h"
#include "calib/time/civil_time.h"
#include "io/csv_write.h"
#include "io/number_text.h"

namespace boresight {
namespace {

std::string Text(double value) { return std::isfinite(value) ? FormatDouble(value) : ""; }

}  // namespace

std::string FormatUtcIso(std::int64_t t_utc_ns) {
  const CivilDateTime t = CivilFromNs(t_utc_ns);
  char text[40];
  std::snprintf(text, sizeof(text), "%04d-%02d-%02dT%02d:%02d:%02d.%06lldZ", t.year, t.month, t.day,
                t.hour, t.minute, t.second, static_cast<long long>(t.nanosecond / 1000));
  return text;
}

void WriteAttitudeCsv(std::ostream& out, const std::string& method,
                      const std::vector<AttitudeRow>& rows) {
  out << "# boresight attitude (" << method
      << "): ned_from_imu = Rz(yaw) Ry(pitch) Rx(roll), degrees; sigmas 1-sigma, degrees; "
         "gyro bias in the imu frame, rad/s\n";
  const std::vector<std::string> header = {"t_log_s",           "t_utc",
                                           "yaw_deg",           "pitch_deg",
                                           "roll_deg",          "sigma_yaw_deg",
                                           "sigma_pitch_deg",   "sigma_roll_deg",
                                           "gyro_bias_x_rad_s", "gyro_bias_y_rad_s",
                                           "gyro_bias_z_rad_s"};
  WriteCsvRecord(out, header);
  for (const AttitudeRow& r : rows) {
    WriteCsvRecord(
        out,
        std::vector<std::string>{
            Text(r.t_log_s), r.t_utc_ns ? FormatUtcIso(*r.t_utc_ns) : "",
            Text(WrapTo360Deg(DegFromRad(r.ned_from_imu.yaw_rad))),
            Text(DegFromRad(r.ned_from_imu.pitch_rad)), Text(DegFromRad(r.ned_from_imu.roll_rad)),
            Text(DegFromRad(r.sigma_yaw_pitch_roll_rad[0])),
            Text(DegFromRad(r.sigma_yaw_pitch_roll_rad[1])),
            Text(DegFromRad(r.sigma_yaw_pitch_roll_rad[2])), Text(r.gyro_bias_in_imu_rad_s.x()),
            Text(r.gyro_bias_in_imu_rad_s.y()), Text(r.gyro_bias_in_imu_rad_s.z())});
  }
  if (!out) throw std::runtime_error("attitude.csv: write failed");
}

void WriteExposuresCsv(std::ostream& out, const std::vector<ExposureRow>& rows) {
  out << "# boresight exposures: time source, paired event, exposure time, ned_from_imu there "
         "(degrees, 1-sigma degrees); camera_clock rows are timed from EXIF alone\n";
  const std::vector<std::string> header = {"image",         "time_source",     "event_index",
                                           "residual_s",    "t_log_s",         "t_utc",
                                           "yaw_deg",       "pitch_deg",       "roll_deg",
                                           "sigma_yaw_deg", "sigma_pitch_deg", "sigma_roll_deg"};
  WriteCsvRecord(out, header);
  for (const ExposureRow& r : rows) {
    std::vector<std::string> row = {r.image,
                                    r.time_source,
                                    r.event_index >= 0 ? std::to_string(r.event_index) : "",
                                    Text(r.residual_s),
                                    r.t_log_s ? Text(*r.t_log_s) : "",
                                    r.t_utc_ns ? FormatUtcIso(*r.t_utc_ns) : ""};
    if (r.ned_from_imu) {
      row.push_back(Text(WrapTo360Deg(DegFromRad(r.ned_from_imu->yaw_rad))));
      row.push_back(Text(DegFromRad(r.ned_from_imu->pitch_rad)));
      row.push_back(Text(DegFromRad(r.ned_from_imu->roll_rad)));
    } else {
      row.resize(row.size() + 3);
    }
    for (int i = 0; i < 3; ++i) row.push_back(Text(DegFromRad(r.sigma_yaw_pitch_roll_rad[i])));
    WriteCsvRecord(out, row);
  }
  if (!out) throw std::runtime_error("exposures.csv: write failed");
}

void WriteEventsCsv(std::ostream& out, const std::vector<EventRow>& rows) {
  out << "# boresight camera events of the log and the photo each was paired with\n";
  const std::vector<std::string> header = {"index",   "source", "sequence",
                                           "t_log_s", "t_utc",  "paired_image"};
  WriteCsvRecord(out, header);
  for (const EventRow& r : rows) {
    WriteCsvRecord(out, std::vector<std::string>{
                            std::to_string(r.index), r.source,
                            r.sequence >= 0 ? std::to_string(r.sequence) : "", Text(r.t_log_s),
                            r.t_utc_ns ? FormatUtcIso(*r.t_utc_ns) : "", r.paired_image});
  }
  if (!out) throw std::runtime_error("events.csv: write failed");
}

}  // namespace boresight
