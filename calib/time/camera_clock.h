// A camera's clock against UTC:
//   t_utc_s = t_cam_s + utc_minus_cam_s + drift_ppm * 1e-6 * (t_cam_s - t_cam_reference_s)
// t_cam_s is the camera's own clock (EXIF DateTimeOriginal + SubSecTimeOriginal, local time,
// read as if it were UTC: NsFromCivil(...) / 1e9, seconds since 1970 of that clock); the offset
// holds at t_cam_reference_s and includes the time zone and the clock's error. The model maps a
// continuous camera time; an EXIF time truncated to a step (1 s without sub-seconds) is best
// mapped from its step's middle, t_cam_s + step / 2. Times are good to about a microsecond
// (doubles around 1.7e9 s).
#pragma once

#include <cstdint>
#include <limits>

namespace boresight {

struct CameraClockModel {
  bool known = false;              // false: nothing determined the offset; do not map
  double t_cam_reference_s = 0.0;  // camera time at which utc_minus_cam_s holds
  double utc_minus_cam_s = 0.0;    // t_utc - t_cam at the reference (s)
  double drift_ppm = 0.0;          // UTC seconds per camera second, minus 1, in 1e-6
  bool drift_fitted = false;       // false: drift held at 0
  double offset_sigma_s = std::numeric_limits<double>::quiet_NaN();   // 1-sigma of the offset
  double drift_sigma_ppm = std::numeric_limits<double>::quiet_NaN();  // 1-sigma (NaN: not fitted)
};

// t_utc_ns (ns since 1970 UTC, POSIX) of a camera time. Throws std::invalid_argument when the
// model is not known or t_cam_s is not finite.
std::int64_t UtcNsFromCamS(const CameraClockModel& clock, double t_cam_s);

}  // namespace boresight
