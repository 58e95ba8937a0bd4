#include "calib/geometry/angles.h"

#include <cmath>

namespace boresight {
namespace {

// Wraps x into (-half_turn, half_turn].
double WrapSymmetric(double x, double half_turn) {
  const double full_turn = 2.0 * half_turn;
  double r = std::fmod(x + half_turn, full_turn);
  if (r <= 0.0) r += full_turn;
  return r - half_turn;
}

// Wraps x into [0, full_turn).
double WrapPositive(double x, double full_turn) {
  double r = std::fmod(x, full_turn);
  if (r < 0.0) r += full_turn;
  if (r >= full_turn) r = 0.0;  // -tiny + full_turn rounds up to full_turn
  return r;
}

}  // namespace

double WrapToPiRad(double angle_rad) { return WrapSymmetric(angle_rad, kPi); }
double WrapTo180Deg(double angle_deg) { return WrapSymmetric(angle_deg, 180.0); }
double WrapTo2PiRad(double angle_rad) { return WrapPositive(angle_rad, 2.0 * kPi); }
double WrapTo360Deg(double angle_deg) { return WrapPositive(angle_deg, 360.0); }

}  // namespace boresight
