// The camera model equals OpenCV 4.6's: projectPoints and undistortPoints with the same camera
// matrix and distortion vector (k1, k2, p1, p2, k3), and OpenCV's pixel convention.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <optional>
#include <vector>

#include "calib/camera/projection.h"
#include "calib/camera/undistortion.h"
#include "test_cameras.h"

namespace boresight {
namespace {

cv::Matx33d CameraMatrix(const CameraIntrinsics& camera) {
  return {camera.fx_px, 0.0, camera.cx_px, 0.0, camera.fy_px, camera.cy_px, 0.0, 0.0, 1.0};
}

std::vector<double> DistortionVector(const CameraIntrinsics& camera) {
  return {camera.k1, camera.k2, camera.p1, camera.p2, camera.k3};
}

TEST(OpenCvEquivalence, ProjectPointInCamEqualsProjectPoints) {
  for (const CameraIntrinsics& camera : {testing::DslrCamera(), testing::WideCamera()}) {
    const std::vector<Eigen::Vector3d> points_in_cam =
        testing::RandomPointsInCam(camera, 1000, 29, 1.1);
    std::vector<cv::Point3d> object_points;
    for (const Eigen::Vector3d& point : points_in_cam) {
      object_points.emplace_back(point.x(), point.y(), point.z());
    }
    std::vector<cv::Point2d> image_points;
    cv::projectPoints(object_points, cv::Vec3d(0.0, 0.0, 0.0), cv::Vec3d(0.0, 0.0, 0.0),
                      CameraMatrix(camera), DistortionVector(camera), image_points);
    ASSERT_EQ(image_points.size(), points_in_cam.size());
    const auto params = camera.ToParams();
    for (size_t i = 0; i < points_in_cam.size(); ++i) {
      Eigen::Vector2d pixel_px;
      ASSERT_TRUE(ProjectPointInCam(params.data(), points_in_cam[i].data(), pixel_px.data()));
      EXPECT_NEAR(pixel_px.x(), image_points[i].x, 1e-9);
      EXPECT_NEAR(pixel_px.y(), image_points[i].y, 1e-9);
    }
  }
}

TEST(OpenCvEquivalence, UndistortToNormalizedAgreesWithUndistortPoints) {
  for (const CameraIntrinsics& camera : {testing::DslrCamera(), testing::WideCamera()}) {
    std::vector<cv::Point2d> pixels;
    for (const Eigen::Vector3d& point : testing::RandomPointsInCam(camera, 1000, 31)) {
      const Eigen::Vector2d pixel_px = *ProjectToPixel(camera, point);
      pixels.emplace_back(pixel_px.x(), pixel_px.y());
    }
    // OpenCV's fixed-point iteration, run long enough to settle at double precision (its default
    // of 5 iterations leaves errors up to 3e-3 in normalised units on the wide camera).
    std::vector<cv::Point2d> opencv_normalized;
    cv::undistortPoints(pixels, opencv_normalized, CameraMatrix(camera), DistortionVector(camera),
                        cv::noArray(), cv::noArray(),
                        cv::TermCriteria(cv::TermCriteria::COUNT, 500, 0.0));
    ASSERT_EQ(opencv_normalized.size(), pixels.size());
    for (size_t i = 0; i < pixels.size(); ++i) {
      const std::optional<Eigen::Vector2d> normalized =
          UndistortToNormalized(camera, Eigen::Vector2d(pixels[i].x, pixels[i].y));
      ASSERT_TRUE(normalized.has_value());
      EXPECT_NEAR(normalized->x(), opencv_normalized[i].x, 1e-14);
      EXPECT_NEAR(normalized->y(), opencv_normalized[i].y, 1e-14);
    }
  }
}

TEST(OpenCvEquivalence, PrincipalPointUsesTheSamePixelOrigin) {
  // OpenCV maps the normalised point (0, 0) to (cx, cy) with pixel centres at integers: a point
  // straight ahead lands where both say it does, without any half-pixel shift.
  const CameraIntrinsics camera = testing::DslrCamera();
  std::vector<cv::Point2d> image_points;
  cv::projectPoints(std::vector<cv::Point3d>{{0.0, 0.0, 3.0}}, cv::Vec3d(0.0, 0.0, 0.0),
                    cv::Vec3d(0.0, 0.0, 0.0), CameraMatrix(camera), DistortionVector(camera),
                    image_points);
  ASSERT_EQ(image_points.size(), 1u);
  EXPECT_EQ(image_points[0].x, camera.cx_px);
  EXPECT_EQ(image_points[0].y, camera.cy_px);
}

}  // namespace
}  // namespace boresight
