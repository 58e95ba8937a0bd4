// Validation of CameraIntrinsics: every field finite, sizes and focal lengths positive, principal
// point near the sensor.
//
// Pixels follow camera.h: the centre of the top-left pixel is (0, 0), so the sensor spans
// [-0.5, width_px - 0.5) x [-0.5, height_px - 0.5). Focal lengths and principal point in pixels,
// distortion coefficients dimensionless.
#pragma once

#include "calib/camera/camera.h"

namespace boresight {

struct IntrinsicsValidationOptions {
  // How far the principal point may lie outside the sensor, as a fraction of the image width
  // (for cx_px) or height (for cy_px). 0 demands a principal point on the sensor.
  double max_principal_point_outside_fraction = 0.5;
};

// Throws std::invalid_argument naming the first offending field and its value when: width_px or
// height_px is not positive; any double is not finite; fx_px or fy_px is not positive; the
// principal point lies further outside the sensor than the options allow. Also throws when the
// options themselves are invalid (negative or non-finite fraction).
void ValidateIntrinsics(const CameraIntrinsics& intrinsics,
                        const IntrinsicsValidationOptions& options = {});

}  // namespace boresight
