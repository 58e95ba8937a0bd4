#include "calib/camera/intrinsics_validation.h"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

namespace boresight {
namespace {

// Shortest text that reads back as the same double ("0.6", not "0.59999999999999998").
std::string FormatDouble(double value) {
  char buffer[64];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

[[noreturn]] void ThrowField(std::string_view field, const std::string& value,
                             std::string_view requirement) {
  throw std::invalid_argument("CameraIntrinsics." + std::string(field) + " = " + value + ": " +
                              std::string(requirement));
}

[[noreturn]] void ThrowField(std::string_view field, double value, std::string_view requirement) {
  ThrowField(field, FormatDouble(value), requirement);
}

[[noreturn]] void ThrowField(std::string_view field, int value, std::string_view requirement) {
  ThrowField(field, std::to_string(value), requirement);
}

void CheckFinite(std::string_view field, double value) {
  if (!std::isfinite(value)) ThrowField(field, value, "must be finite");
}

// The principal point coordinate `value_px` must lie within the sensor interval
// [-0.5, size_px - 0.5), widened by fraction * size_px on both sides.
void CheckPrincipalPoint(std::string_view field, double value_px, int size_px, double fraction) {
  const double margin_px = fraction * size_px;
  const double low_px = -0.5 - margin_px;
  const double high_px = size_px - 0.5 + margin_px;
  if (value_px < low_px || value_px > high_px) {
    ThrowField(field, value_px,
               "principal point too far outside the image (allowed [" + FormatDouble(low_px) +
                   ", " + FormatDouble(high_px) + "] px)");
  }
}

}  // namespace

void ValidateIntrinsics(const CameraIntrinsics& intrinsics,
                        const IntrinsicsValidationOptions& options) {
  const double fraction = options.max_principal_point_outside_fraction;
  if (!std::isfinite(fraction) || fraction < 0.0) {
    throw std::invalid_argument(
        "IntrinsicsValidationOptions.max_principal_point_outside_fraction = " +
        FormatDouble(fraction) + ": must be finite and non-negative");
  }
  if (intrinsics.width_px <= 0) ThrowField("width_px", intrinsics.width_px, "must be positive");
  if (intrinsics.height_px <= 0) ThrowField("height_px", intrinsics.height_px, "must be positive");
  CheckFinite("fx_px", intrinsics.fx_px);
  CheckFinite("fy_px", intrinsics.fy_px);
  CheckFinite("cx_px", intrinsics.cx_px);
  CheckFinite("cy_px", intrinsics.cy_px);
  CheckFinite("k1", intrinsics.k1);
  CheckFinite("k2", intrinsics.k2);
  CheckFinite("p1", intrinsics.p1);
  CheckFinite("p2", intrinsics.p2);
  CheckFinite("k3", intrinsics.k3);
  if (intrinsics.fx_px <= 0.0) ThrowField("fx_px", intrinsics.fx_px, "must be positive");
  if (intrinsics.fy_px <= 0.0) ThrowField("fy_px", intrinsics.fy_px, "must be positive");
  CheckPrincipalPoint("cx_px", intrinsics.cx_px, intrinsics.width_px, fraction);
  CheckPrincipalPoint("cy_px", intrinsics.cy_px, intrinsics.height_px, fraction);
}

}  // namespace boresight
