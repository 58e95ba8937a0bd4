#include "calib/time/camera_clock.h"

#include <cmath>
#include <stdexcept>

namespace boresight {

std::int64_t UtcNsFromCamS(const CameraClockModel& clock, double t_cam_s) {
  if (!clock.known) throw std::invalid_argument("camera clock: the offset to UTC is not known");
  if (!std::isfinite(t_cam_s)) throw std::invalid_argument("camera clock: t_cam_s is not finite");
  // Whole seconds kept apart from the fraction so that the sum stays exact in int64.
  const double whole_s = std::floor(t_cam_s);
  const double dt_s = t_cam_s - clock.t_cam_reference_s;
  const double correction_s =
      (t_cam_s - whole_s) + clock.utc_minus_cam_s + clock.drift_ppm * 1e-6 * dt_s;
  return static_cast<std::int64_t>(whole_s) * 1'000'000'000 + std::llround(correction_s * 1e9);
}

}  // namespace boresight
