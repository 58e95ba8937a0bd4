#include "calib/camera/projection.h"

#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "test_cameras.h"

namespace boresight {
namespace {

CameraIntrinsics NoDistortionCamera() {
  CameraIntrinsics camera;
  camera.width_px = 640;
  camera.height_px = 480;
  camera.fx_px = 500.0;
  camera.fy_px = 510.0;
  camera.cx_px = 319.5;  // the geometric centre of a 640 x 480 sensor
  camera.cy_px = 239.5;
  return camera;
}

TEST(PixelConvention, PrincipalPointIsTheImageOfTheOpticalAxis) {
  for (const CameraIntrinsics& camera : {testing::DslrCamera(), testing::WideCamera()}) {
    const std::optional<Eigen::Vector2d> pixel_px =
        ProjectToPixel(camera, Eigen::Vector3d(0.0, 0.0, 7.3));
    ASSERT_TRUE(pixel_px.has_value());
    EXPECT_EQ(pixel_px->x(), camera.cx_px);
    EXPECT_EQ(pixel_px->y(), camera.cy_px);
  }
}

TEST(PixelConvention, CentreOfTheTopLeftPixelIsTheOrigin) {
  const CameraIntrinsics camera = NoDistortionCamera();
  // The ray through the centre of the top-left pixel, (0, 0) in the project's convention.
  const Eigen::Vector3d point_in_cam(-camera.cx_px / camera.fx_px, -camera.cy_px / camera.fy_px,
                                     1.0);
  const std::optional<Eigen::Vector2d> pixel_px = ProjectToPixel(camera, 4.0 * point_in_cam);
  ASSERT_TRUE(pixel_px.has_value());
  EXPECT_NEAR(pixel_px->x(), 0.0, 1e-12);
  EXPECT_NEAR(pixel_px->y(), 0.0, 1e-12);
  // With cx = (width - 1) / 2 the optical axis meets the midpoint of the sensor edges -0.5 and
  // width - 0.5: the two outer edges project symmetrically.
  const double half_width_normalized = 0.5 * camera.width_px / camera.fx_px;
  const auto left = ProjectToPixel(camera, Eigen::Vector3d(-half_width_normalized, 0.0, 1.0));
  const auto right = ProjectToPixel(camera, Eigen::Vector3d(half_width_normalized, 0.0, 1.0));
  ASSERT_TRUE(left.has_value() && right.has_value());
  EXPECT_NEAR(left->x(), -0.5, 1e-12);
  EXPECT_NEAR(right->x(), camera.width_px - 0.5, 1e-12);
}

TEST(PixelConvention, ContainsPixelEdges) {
  const CameraIntrinsics camera = NoDistortionCamera();
  EXPECT_TRUE(camera.ContainsPixel({0.0, 0.0}));
  EXPECT_TRUE(camera.ContainsPixel({-0.5, -0.5}));
  EXPECT_FALSE(camera.ContainsPixel({std::nextafter(-0.5, -1.0), 0.0}));
  EXPECT_FALSE(camera.ContainsPixel({0.0, std::nextafter(-0.5, -1.0)}));
  EXPECT_TRUE(camera.ContainsPixel({639.0, 479.0}));
  EXPECT_TRUE(camera.ContainsPixel({std::nextafter(639.5, 0.0), std::nextafter(479.5, 0.0)}));
  EXPECT_FALSE(camera.ContainsPixel({639.5, 0.0}));
  EXPECT_FALSE(camera.ContainsPixel({0.0, 479.5}));
}

TEST(ProjectToPixel, KnownValueWithDistortion) {
  CameraIntrinsics camera = NoDistortionCamera();
  camera.k1 = -0.2;
  camera.k2 = 0.05;
  camera.p1 = 0.001;
  camera.p2 = -0.002;
  camera.k3 = 0.01;
  // x = 0.2, y = -0.1: r2 = 0.05, radial = 1 - 0.01 + 0.000125 + 0.00000125 = 0.99012625,
  // x_d = 0.19802525 + 0.001 * 2 * (-0.02) - 0.002 * (0.05 + 0.08) = 0.19772525,
  // y_d = -0.099012625 + 0.001 * (0.05 + 0.02) - 0.002 * 2 * (-0.02) = -0.098862625.
  const std::optional<Eigen::Vector2d> pixel_px =
      ProjectToPixel(camera, Eigen::Vector3d(0.4, -0.2, 2.0));
  ASSERT_TRUE(pixel_px.has_value());
  EXPECT_NEAR(pixel_px->x(), 500.0 * 0.19772525 + 319.5, 1e-10);
  EXPECT_NEAR(pixel_px->y(), 510.0 * -0.098862625 + 239.5, 1e-10);
}

TEST(ProjectToPixel, WorkedExampleOfTheDocumentation) {
  // docs/camera.md: the Lund door camera (COLMAP SIMPLE_RADIAL 2435.38 648 968 -0.0336422).
  CameraIntrinsics camera;
  camera.width_px = 1296;
  camera.height_px = 1936;
  camera.fx_px = 2435.38;
  camera.fy_px = 2435.38;
  camera.cx_px = 647.5;
  camera.cy_px = 967.5;
  camera.k1 = -0.0336422;
  const std::optional<Eigen::Vector2d> pixel_px =
      ProjectToPixel(camera, Eigen::Vector3d(0.4, -0.3, 2.0));
  ASSERT_TRUE(pixel_px.has_value());
  EXPECT_NEAR(pixel_px->x(), 2435.38 * 0.1995794725 + 647.5, 1e-9);
  EXPECT_NEAR(pixel_px->y(), 2435.38 * -0.149684604375 + 967.5, 1e-9);
  EXPECT_NEAR(pixel_px->x(), 1133.55186, 5e-6);
  EXPECT_NEAR(pixel_px->y(), 602.96111, 5e-6);
}

TEST(ProjectToPixel, EqualsTheTemplateProjection) {
  const CameraIntrinsics camera = testing::WideCamera();
  const auto params = camera.ToParams();
  for (const Eigen::Vector3d& point_in_cam : testing::RandomPointsInCam(camera, 200, 11)) {
    Eigen::Vector2d expected_px;
    ASSERT_TRUE(ProjectPointInCam(params.data(), point_in_cam.data(), expected_px.data()));
    const std::optional<Eigen::Vector2d> pixel_px = ProjectToPixel(camera, point_in_cam);
    ASSERT_TRUE(pixel_px.has_value());
    EXPECT_EQ(*pixel_px, expected_px);
  }
}

TEST(ProjectToPixel, PointsNotInFrontOfTheCameraHaveNoPixel) {
  const CameraIntrinsics camera = testing::DslrCamera();
  EXPECT_FALSE(ProjectToPixel(camera, Eigen::Vector3d(0.1, 0.2, 0.0)).has_value());
  EXPECT_FALSE(ProjectToPixel(camera, Eigen::Vector3d(0.1, 0.2, -3.0)).has_value());
  EXPECT_FALSE(ProjectToPixelWithJacobians(camera, Eigen::Vector3d(0.0, 0.0, -1.0)).has_value());
  EXPECT_TRUE(ProjectToPixel(camera, Eigen::Vector3d(0.1, 0.2, 1e-3)).has_value());
}

// Jacobians by ceres::Jet automatic differentiation of ProjectPointInCam: 9 intrinsics, then the
// 3 point coordinates.
using Jet = ceres::Jet<double, kNumIntrinsics + 3>;

struct JetJacobians {
  Eigen::Vector2d pixel_px;
  Eigen::Matrix<double, 2, 3> d_pixel_d_point_in_cam;
  Eigen::Matrix<double, 2, kNumIntrinsics> d_pixel_d_intrinsics;
};

JetJacobians JacobiansByJet(const CameraIntrinsics& camera, const Eigen::Vector3d& point_in_cam) {
  const auto params = camera.ToParams();
  std::array<Jet, kNumIntrinsics> params_jet;
  for (int i = 0; i < kNumIntrinsics; ++i) params_jet[i] = Jet(params[i], i);
  std::array<Jet, 3> point_jet;
  for (int i = 0; i < 3; ++i) point_jet[i] = Jet(point_in_cam[i], kNumIntrinsics + i);
  std::array<Jet, 2> pixel_jet;
  EXPECT_TRUE(ProjectPointInCam(params_jet.data(), point_jet.data(), pixel_jet.data()));
  JetJacobians result;
  for (int row = 0; row < 2; ++row) {
    result.pixel_px[row] = pixel_jet[row].a;
    result.d_pixel_d_intrinsics.row(row) = pixel_jet[row].v.head<kNumIntrinsics>().transpose();
    result.d_pixel_d_point_in_cam.row(row) = pixel_jet[row].v.tail<3>().transpose();
  }
  return result;
}

// Each entry within tolerance * (1 + |expected entry|).
template <typename Matrix>
void ExpectMatrixNear(const Matrix& actual, const Matrix& expected, double tolerance) {
  for (int row = 0; row < actual.rows(); ++row) {
    for (int col = 0; col < actual.cols(); ++col) {
      EXPECT_NEAR(actual(row, col), expected(row, col),
                  tolerance * (1.0 + std::abs(expected(row, col))))
          << "entry (" << row << ", " << col << ")";
    }
  }
}

TEST(ProjectionJacobians, MatchCeresJetAutomaticDifferentiation) {
  for (const CameraIntrinsics& camera : {testing::DslrCamera(), testing::WideCamera()}) {
    for (const Eigen::Vector3d& point_in_cam : testing::RandomPointsInCam(camera, 100, 5, 1.1)) {
      const std::optional<PixelWithJacobians> analytic =
          ProjectToPixelWithJacobians(camera, point_in_cam);
      ASSERT_TRUE(analytic.has_value());
      const JetJacobians automatic = JacobiansByJet(camera, point_in_cam);
      // Jet divides by multiplying with the reciprocal: values agree to rounding only.
      EXPECT_LE((analytic->pixel_px - automatic.pixel_px).norm(), 1e-9);
      ExpectMatrixNear(analytic->d_pixel_d_point_in_cam, automatic.d_pixel_d_point_in_cam, 1e-12);
      ExpectMatrixNear(analytic->d_pixel_d_intrinsics, automatic.d_pixel_d_intrinsics, 1e-12);
    }
  }
}

TEST(ProjectionJacobians, MatchCentralDifferences) {
  for (const CameraIntrinsics& camera : {testing::DslrCamera(), testing::WideCamera()}) {
    const auto params = camera.ToParams();
    for (const Eigen::Vector3d& point_in_cam : testing::RandomPointsInCam(camera, 50, 9, 1.1)) {
      const std::optional<PixelWithJacobians> analytic =
          ProjectToPixelWithJacobians(camera, point_in_cam);
      ASSERT_TRUE(analytic.has_value());

      Eigen::Matrix<double, 2, 3> numeric_point;
      for (int i = 0; i < 3; ++i) {
        const double step = 1e-6 * point_in_cam.z();
        Eigen::Vector3d plus = point_in_cam;
        Eigen::Vector3d minus = point_in_cam;
        plus[i] += step;
        minus[i] -= step;
        numeric_point.col(i) =
            (*ProjectToPixel(camera, plus) - *ProjectToPixel(camera, minus)) / (2.0 * step);
      }
      ExpectMatrixNear(analytic->d_pixel_d_point_in_cam, numeric_point, 1e-6);

      Eigen::Matrix<double, 2, kNumIntrinsics> numeric_intrinsics;
      for (int i = 0; i < kNumIntrinsics; ++i) {
        const double step = 1e-6 * std::max(1.0, std::abs(params[i]));
        auto plus = params;
        auto minus = params;
        plus[i] += step;
        minus[i] -= step;
        const CameraIntrinsics camera_plus =
            CameraIntrinsics::FromParams(plus.data(), camera.width_px, camera.height_px);
        const CameraIntrinsics camera_minus =
            CameraIntrinsics::FromParams(minus.data(), camera.width_px, camera.height_px);
        numeric_intrinsics.col(i) = (*ProjectToPixel(camera_plus, point_in_cam) -
                                     *ProjectToPixel(camera_minus, point_in_cam)) /
                                    (2.0 * step);
      }
      ExpectMatrixNear(analytic->d_pixel_d_intrinsics, numeric_intrinsics, 1e-6);
    }
  }
}

}  // namespace
}  // namespace boresight
