#include "calib/camera/intrinsics_validation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "test_cameras.h"

namespace boresight {
namespace {

using ::testing::HasSubstr;

// The message of the std::invalid_argument that ValidateIntrinsics throws, or "" when it does not.
std::string ValidationMessage(const CameraIntrinsics& camera,
                              const IntrinsicsValidationOptions& options = {}) {
  try {
    ValidateIntrinsics(camera, options);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

CameraIntrinsics Modified(const std::function<void(CameraIntrinsics&)>& change) {
  CameraIntrinsics camera = testing::DslrCamera();
  change(camera);
  return camera;
}

TEST(ValidateIntrinsics, AcceptsRealisticCameras) {
  EXPECT_NO_THROW(ValidateIntrinsics(testing::DslrCamera()));
  EXPECT_NO_THROW(ValidateIntrinsics(testing::WideCamera()));
}

TEST(ValidateIntrinsics, RejectsNonPositiveSizes) {
  EXPECT_THAT(ValidationMessage(Modified([](CameraIntrinsics& c) { c.width_px = 0; })),
              HasSubstr("width_px = 0"));
  EXPECT_THAT(ValidationMessage(Modified([](CameraIntrinsics& c) { c.height_px = -4; })),
              HasSubstr("height_px = -4"));
}

TEST(ValidateIntrinsics, RejectsNonPositiveFocalLengths) {
  EXPECT_THAT(ValidationMessage(Modified([](CameraIntrinsics& c) { c.fx_px = 0.0; })),
              HasSubstr("fx_px = 0"));
  EXPECT_THAT(ValidationMessage(Modified([](CameraIntrinsics& c) { c.fy_px = -1200.5; })),
              HasSubstr("fy_px = -1200.5"));
}

TEST(ValidateIntrinsics, RejectsNonFiniteValuesNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THAT(ValidationMessage(Modified([&](CameraIntrinsics& c) { c.fx_px = inf; })),
              HasSubstr("fx_px = inf"));
  EXPECT_THAT(ValidationMessage(Modified([&](CameraIntrinsics& c) { c.fy_px = nan; })),
              HasSubstr("fy_px = nan"));
  EXPECT_THAT(ValidationMessage(Modified([&](CameraIntrinsics& c) { c.cx_px = nan; })),
              HasSubstr("cx_px = nan"));
  EXPECT_THAT(ValidationMessage(Modified([&](CameraIntrinsics& c) { c.cy_px = -inf; })),
              HasSubstr("cy_px = -inf"));
  EXPECT_THAT(ValidationMessage(Modified([&](CameraIntrinsics& c) { c.k1 = nan; })),
              HasSubstr("k1 = nan"));
  EXPECT_THAT(ValidationMessage(Modified([&](CameraIntrinsics& c) { c.k2 = inf; })),
              HasSubstr("k2 = inf"));
  EXPECT_THAT(ValidationMessage(Modified([&](CameraIntrinsics& c) { c.p1 = nan; })),
              HasSubstr("p1 = nan"));
  EXPECT_THAT(ValidationMessage(Modified([&](CameraIntrinsics& c) { c.p2 = nan; })),
              HasSubstr("p2 = nan"));
  EXPECT_THAT(ValidationMessage(Modified([&](CameraIntrinsics& c) { c.k3 = -inf; })),
              HasSubstr("k3 = -inf"));
}

TEST(ValidateIntrinsics, PrincipalPointLimitsAreHalfAnImageOutsideTheSensor) {
  // Width 6000: the sensor spans [-0.5, 5999.5); half an image more on each side allows
  // [-3000.5, 8999.5].
  EXPECT_NO_THROW(ValidateIntrinsics(Modified([](CameraIntrinsics& c) { c.cx_px = -3000.5; })));
  EXPECT_NO_THROW(ValidateIntrinsics(Modified([](CameraIntrinsics& c) { c.cx_px = 8999.5; })));
  const std::string low = ValidationMessage(Modified([](CameraIntrinsics& c) { c.cx_px = -3001; }));
  EXPECT_THAT(low, HasSubstr("cx_px = -3001"));
  EXPECT_THAT(low, HasSubstr("[-3000.5, 8999.5]"));
  EXPECT_THAT(ValidationMessage(Modified([](CameraIntrinsics& c) { c.cy_px = 6000.0; })),
              HasSubstr("cy_px = 6000"));
  // Height 4000: [-2000.5, 5999.5].
  EXPECT_NO_THROW(ValidateIntrinsics(Modified([](CameraIntrinsics& c) { c.cy_px = 5999.5; })));
}

TEST(ValidateIntrinsics, PrincipalPointOnTheSensorWhenTheFractionIsZero) {
  const IntrinsicsValidationOptions strict{.max_principal_point_outside_fraction = 0.0};
  EXPECT_NO_THROW(
      ValidateIntrinsics(Modified([](CameraIntrinsics& c) { c.cx_px = -0.5; }), strict));
  EXPECT_THAT(ValidationMessage(Modified([](CameraIntrinsics& c) { c.cx_px = -0.6; }), strict),
              HasSubstr("cx_px = -0.6"));
  EXPECT_THAT(
      ValidationMessage(testing::DslrCamera(),
                        IntrinsicsValidationOptions{.max_principal_point_outside_fraction = -1.0}),
      HasSubstr("max_principal_point_outside_fraction"));
}

}  // namespace
}  // namespace boresight
