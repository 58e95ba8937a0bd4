#include "calib/camera/undistortion.h"

#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>

#include "calib/camera/distortion.h"
#include "calib/camera/projection.h"
#include "test_cameras.h"

namespace boresight {
namespace {

TEST(UndistortToNormalized, InvertsTheProjection) {
  for (const CameraIntrinsics& camera : {testing::DslrCamera(), testing::WideCamera()}) {
    for (const Eigen::Vector3d& point_in_cam : testing::RandomPointsInCam(camera, 2000, 3, 1.1)) {
      const Eigen::Vector2d pixel_px = *ProjectToPixel(camera, point_in_cam);
      const std::optional<Eigen::Vector2d> normalized = UndistortToNormalized(camera, pixel_px);
      ASSERT_TRUE(normalized.has_value()) << pixel_px.transpose();
      const Eigen::Vector2d expected = point_in_cam.head<2>() / point_in_cam.z();
      EXPECT_LE((*normalized - expected).norm(), 1e-14) << pixel_px.transpose();
      const Eigen::Vector3d ray_point(normalized->x(), normalized->y(), 1.0);
      EXPECT_LE((*ProjectToPixel(camera, ray_point) - pixel_px).norm(), 1e-9);
    }
  }
}

TEST(UndistortToNormalized, ConvergesOverTheWholeSensorIncludingCorners) {
  for (const CameraIntrinsics& camera : {testing::DslrCamera(), testing::WideCamera()}) {
    const double w = camera.width_px;
    const double h = camera.height_px;
    for (double u : {-0.5, 0.0, 0.25 * w, 0.5 * w, 0.75 * w, w - 1.0, w - 0.5}) {
      for (double v : {-0.5, 0.0, 0.25 * h, 0.5 * h, 0.75 * h, h - 1.0, h - 0.5}) {
        const Eigen::Vector2d pixel_px(u, v);
        const std::optional<Eigen::Vector2d> normalized = UndistortToNormalized(camera, pixel_px);
        ASSERT_TRUE(normalized.has_value()) << pixel_px.transpose();
        const Eigen::Vector3d ray_point(normalized->x(), normalized->y(), 1.0);
        EXPECT_LE((*ProjectToPixel(camera, ray_point) - pixel_px).norm(), 1e-9);
      }
    }
  }
}

TEST(UndistortToNormalized, NoDistortionIsTheInverseCameraMatrix) {
  CameraIntrinsics camera;
  camera.width_px = 100;
  camera.height_px = 80;
  camera.fx_px = 50.0;
  camera.fy_px = 40.0;
  camera.cx_px = 49.5;
  camera.cy_px = 39.5;
  const std::optional<Eigen::Vector2d> normalized =
      UndistortToNormalized(camera, Eigen::Vector2d(99.5, -0.5));
  ASSERT_TRUE(normalized.has_value());
  EXPECT_DOUBLE_EQ(normalized->x(), 1.0);
  EXPECT_DOUBLE_EQ(normalized->y(), -1.0);
}

TEST(UndistortToNormalized, ReportsPixelsBeyondTheFoldOfTheDistortion) {
  // r_d = r (1 - 0.5 r^2) rises to its maximum sqrt(2/3) * 2/3 = 0.5443 at r = sqrt(2/3) and
  // falls after it: distorted radii above 0.5443 have no preimage.
  CameraIntrinsics camera;
  camera.width_px = 2000;
  camera.height_px = 2000;
  camera.fx_px = 1000.0;
  camera.fy_px = 1000.0;
  camera.cx_px = 999.5;
  camera.cy_px = 999.5;
  camera.k1 = -0.5;
  EXPECT_FALSE(UndistortToNormalized(camera, Eigen::Vector2d(999.5 + 700.0, 999.5)).has_value());
  EXPECT_FALSE(RayInCamFromPixel(camera, Eigen::Vector2d(999.5, 999.5 - 600.0)).has_value());
  EXPECT_FALSE(UndistortPixel(camera, Eigen::Vector2d(999.5 + 400.0, 999.5 + 400.0)).has_value());

  // Just inside the fold the inverse exists and lies on the rising branch, r < sqrt(2/3).
  const std::optional<Eigen::Vector2d> inside =
      UndistortToNormalized(camera, Eigen::Vector2d(999.5 + 540.0, 999.5));
  ASSERT_TRUE(inside.has_value());
  EXPECT_LT(inside->norm(), std::sqrt(2.0 / 3.0));
  const double r = inside->x();
  EXPECT_NEAR(r * (1.0 - 0.5 * r * r), 0.54, 1e-13);
  EXPECT_NEAR(inside->y(), 0.0, 1e-15);
}

TEST(UndistortToNormalized, ReportsNonConvergenceWithinTooFewIterations) {
  const CameraIntrinsics camera = testing::WideCamera();
  const Eigen::Vector2d corner_px(-0.5, -0.5);
  EXPECT_FALSE(UndistortToNormalized(camera, corner_px, {.max_iterations = 1}).has_value());
  EXPECT_TRUE(UndistortToNormalized(camera, corner_px, {.max_iterations = 50}).has_value());
}

TEST(UndistortToNormalized, RejectsInvalidOptions) {
  const CameraIntrinsics camera = testing::DslrCamera();
  const Eigen::Vector2d pixel_px(10.0, 20.0);
  EXPECT_THROW(UndistortToNormalized(camera, pixel_px, {.max_iterations = 0}),
               std::invalid_argument);
  EXPECT_THROW(UndistortToNormalized(camera, pixel_px, {.max_residual = 0.0}),
               std::invalid_argument);
  EXPECT_THROW(UndistortToNormalized(camera, pixel_px, {.max_residual = -1e-9}),
               std::invalid_argument);
}

TEST(RayInCamFromPixel, UnitRayThroughThePoint) {
  const CameraIntrinsics camera = testing::WideCamera();
  for (const Eigen::Vector3d& point_in_cam : testing::RandomPointsInCam(camera, 300, 17)) {
    const std::optional<Eigen::Vector3d> ray_in_cam =
        RayInCamFromPixel(camera, *ProjectToPixel(camera, point_in_cam));
    ASSERT_TRUE(ray_in_cam.has_value());
    EXPECT_NEAR(ray_in_cam->norm(), 1.0, 1e-15);
    EXPECT_GT(ray_in_cam->z(), 0.0);
    EXPECT_LE((*ray_in_cam - point_in_cam.normalized()).norm(), 1e-12);
  }
}

TEST(UndistortPixel, EqualsTheProjectionWithoutDistortion) {
  const CameraIntrinsics camera = testing::DslrCamera();
  CameraIntrinsics pinhole = camera;
  pinhole.k1 = pinhole.k2 = pinhole.p1 = pinhole.p2 = pinhole.k3 = 0.0;
  for (const Eigen::Vector3d& point_in_cam : testing::RandomPointsInCam(camera, 300, 23)) {
    const std::optional<Eigen::Vector2d> undistorted_px =
        UndistortPixel(camera, *ProjectToPixel(camera, point_in_cam));
    ASSERT_TRUE(undistorted_px.has_value());
    EXPECT_LE((*undistorted_px - *ProjectToPixel(pinhole, point_in_cam)).norm(), 1e-8);
  }
  // The principal point is a fixed point of the undistortion.
  const Eigen::Vector2d principal_point_px(camera.cx_px, camera.cy_px);
  EXPECT_EQ(*UndistortPixel(camera, principal_point_px), principal_point_px);
}

TEST(DistortNormalizedPoint, JacobianMatchesCentralDifferences) {
  const CameraIntrinsics camera = testing::WideCamera();
  const Eigen::Vector2d normalized(0.7, -0.45);
  Eigen::Matrix2d analytic;
  DistortNormalizedPoint(camera, normalized, &analytic);
  const double step = 1e-6;
  for (int i = 0; i < 2; ++i) {
    Eigen::Vector2d plus = normalized;
    Eigen::Vector2d minus = normalized;
    plus[i] += step;
    minus[i] -= step;
    const Eigen::Vector2d numeric =
        (DistortNormalizedPoint(camera, plus) - DistortNormalizedPoint(camera, minus)) /
        (2.0 * step);
    EXPECT_NEAR(analytic(0, i), numeric.x(), 1e-8);
    EXPECT_NEAR(analytic(1, i), numeric.y(), 1e-8);
  }
}

}  // namespace
}  // namespace boresight
