#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "calib/camera/camera.h"
#include "calib/estimate/control_point.h"
#include "io/control_points_io.h"
#include "io/input_error.h"

namespace boresight {
namespace {

const char kSource[] = "observations.csv";

ControlPoint Point(const std::string& id) {
  ControlPoint point;
  point.id = id;
  return point;
}

ImageObservation Observation(const std::string& image, const std::string& point_id, double u_px,
                             double v_px, int line) {
  ImageObservation observation;
  observation.image_name = image;
  observation.point_id = point_id;
  observation.pixel_px = Eigen::Vector2d(u_px, v_px);
  observation.source_line = line;
  return observation;
}

CameraIntrinsics Camera() {
  CameraIntrinsics camera;
  camera.width_px = 6000;
  camera.height_px = 4000;
  camera.fx_px = camera.fy_px = 3000.0;
  camera.cx_px = 2999.5;
  camera.cy_px = 1999.5;
  return camera;
}

// The problems ValidateObservations throws (empty when it does not throw).
std::vector<InputError> Problems(const std::vector<ImageObservation>& observations,
                                 const std::optional<CameraIntrinsics>& camera,
                                 const ObservationCheckOptions& options = {}) {
  const std::vector<ControlPoint> points = {Point("P1"), Point("P2")};
  try {
    ValidateObservations(observations, points, camera, kSource, options);
  } catch (const InputErrorList& list) {
    EXPECT_EQ(list.source(), kSource);
    EXPECT_EQ(list.line(), 0);
    for (const InputError& error : list.errors()) {
      EXPECT_NE(std::string(list.what()).find(error.what()), std::string::npos);
    }
    return list.errors();
  }
  return {};
}

TEST(ValidateObservations, AcceptsGoodObservations) {
  EXPECT_NO_THROW(ValidateObservations(
      {Observation("a.jpg", "P1", 10, 20, 2), Observation("b.jpg", "P2", 5999.4, 3999.4, 3)},
      {Point("P1"), Point("P2")}, Camera(), kSource));
}

TEST(ValidateObservations, ReportsUnknownPointsWithTheirLines) {
  const std::vector<InputError> problems =
      Problems({Observation("a.jpg", "P1", 1, 1, 2), Observation("a.jpg", "P9", 1, 1, 3),
                Observation("b.jpg", "P9", 1, 1, 7)},
               std::nullopt);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_STREQ(problems[0].what(),
               "observations.csv:3: column point_id: unknown control point 'P9'");
  EXPECT_EQ(problems[1].line(), 7);
}

TEST(ValidateObservations, PixelsMustLieOnTheSensor) {
  // Sensor of 6000 x 4000 px: [-0.5, 5999.5) x [-0.5, 3999.5).
  const std::vector<InputError> problems = Problems(
      {Observation("a.jpg", "P1", -0.5, -0.5, 2), Observation("a.jpg", "P2", 5999.5, 10, 3),
       Observation("b.jpg", "P1", 10, 3999.5, 4), Observation("b.jpg", "P2", -0.51, 10, 5),
       Observation("c.jpg", "P1", 100, -0.6, 6)},
      Camera());
  ASSERT_EQ(problems.size(), 4u);
  EXPECT_STREQ(problems[0].what(),
               "observations.csv:3: column u_px: pixel (5999.5, 10) lies outside the 6000 x 4000 "
               "px image (u_px in [-0.5, 5999.5), v_px in [-0.5, 3999.5))");
  EXPECT_EQ(problems[1].line(), 4);
  EXPECT_EQ(problems[1].key(), "column v_px");
  EXPECT_EQ(problems[2].line(), 5);
  EXPECT_EQ(problems[2].key(), "column u_px");
  EXPECT_EQ(problems[3].line(), 6);
  EXPECT_EQ(problems[3].key(), "column v_px");
}

TEST(ValidateObservations, WithoutCameraPixelsAreNotChecked) {
  EXPECT_TRUE(Problems({Observation("a.jpg", "P1", -1e6, 1e9, 2)}, std::nullopt).empty());
}

TEST(ValidateObservations, CollectsAllProblemsInFileOrder) {
  const std::vector<InputError> problems =
      Problems({Observation("a.jpg", "X", 1, 1, 2), Observation("a.jpg", "P1", 7000, 1, 3),
                Observation("a.jpg", "Y", -3, 1, 4)},
               Camera());
  ASSERT_EQ(problems.size(), 4u);
  EXPECT_EQ(problems[0].line(), 2);
  EXPECT_EQ(problems[1].line(), 3);
  EXPECT_EQ(problems[2].line(), 4);
  EXPECT_EQ(problems[2].key(), "column point_id");
  EXPECT_EQ(problems[3].line(), 4);
  EXPECT_EQ(problems[3].key(), "column u_px");
}

TEST(ValidateObservations, TiePointsNeedTwoImagesWhenAllowed) {
  const std::vector<ImageObservation> observations = {
      Observation("a.jpg", "T1", 1, 1, 2), Observation("b.jpg", "T1", 1, 1, 3),
      Observation("a.jpg", "T2", 1, 1, 4), Observation("a.jpg", "P1", 1, 1, 5)};
  EXPECT_EQ(Problems(observations, std::nullopt).size(), 3u);
  const std::vector<InputError> problems =
      Problems(observations, std::nullopt, ObservationCheckOptions{.allow_tie_points = true});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_STREQ(problems[0].what(),
               "observations.csv:4: column point_id: 'T2' is no control point, and as a tie point "
               "it is observed in one image only");
}

}  // namespace
}  // namespace boresight
