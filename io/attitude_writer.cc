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

}  // namespace boresight
