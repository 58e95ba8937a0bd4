// Angle units and wrapping. SI (radians) inside the code; degrees only at input/output.
#pragma once

#include <numbers>

namespace boresight {

inline constexpr double kPi = std::numbers::pi;

constexpr double RadFromDeg(double angle_deg) { return angle_deg * (kPi / 180.0); }
constexpr double DegFromRad(double angle_rad) { return angle_rad * (180.0 / kPi); }

// Wraps to (-pi, pi]: the range of every angle difference before a statistic.
double WrapToPiRad(double angle_rad);
// Wraps to (-180, 180].
double WrapTo180Deg(double angle_deg);
// Wraps to [0, 2 pi): the output range of yaw.
double WrapTo2PiRad(double angle_rad);
// Wraps to [0, 360).
double WrapTo360Deg(double angle_deg);

}  // namespace boresight
