#include "calib/imu/filter_chi_square.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace boresight {

double ChiSquareCdf(int dof, double x) {
  if (!(x >= 0.0)) {
    throw std::invalid_argument("ChiSquareCdf: x must be >= 0, got " + std::to_string(x));
  }
  switch (dof) {
    case 1:
      return std::erf(std::sqrt(0.5 * x));
    case 2:
      return -std::expm1(-0.5 * x);
    case 3:
      return std::erf(std::sqrt(0.5 * x)) -
             std::sqrt(2.0 * x / std::numbers::pi) * std::exp(-0.5 * x);
    default:
      throw std::invalid_argument("ChiSquareCdf: dof must be 1, 2 or 3, got " +
                                  std::to_string(dof));
  }
}

double ChiSquareQuantile(int dof, double probability) {
  if (!(probability > 0.0 && probability < 1.0)) {
    throw std::invalid_argument("ChiSquareQuantile: probability must be in (0, 1), got " +
                                std::to_string(probability));
  }
  double low = 0.0;
  double high = 1.0;
  while (ChiSquareCdf(dof, high) < probability) high *= 2.0;  // also checks dof
  while (high - low > 1e-12 * high) {
    const double mid = 0.5 * (low + high);
    if (ChiSquareCdf(dof, mid) < probability) {
      low = mid;
    } else {
      high = mid;
    }
  }
  return 0.5 * (low + high);
}

}  // namespace boresight
