// Resection on simulated façades: exact recovery, honest covariance, gross-error rejection,
// agreement with OpenCV, and clear failures for bad geometry.
#include "calib/estimate/resection.h"

#include <cmath>
#include <map>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "calib/geometry/angles.h"
#include "calib/sim/facade_scene.h"

namespace boresight {
namespace {

std::map<std::string, ControlPoint> ById(const std::vector<ControlPoint>& points) {
  std::map<std::string, ControlPoint> by_id;
  for (const ControlPoint& p : points) by_id[p.id] = p;
  return by_id;
}

std::vector<ImageObservation> OfImage(const FacadeScene& scene, const std::string& name) {
  std::vector<ImageObservation> out;
  for (const ImageObservation& o : scene.observations) {
    if (o.image_name == name) out.push_back(o);
  }
  return out;
}

FacadeSceneOptions NoiseFree() {
  FacadeSceneOptions options;
  options.pixel_sigma_px = 0.0;
  options.control_sigma_m = 0.0;
  options.num_blunders = 0;
  options.num_images = 6;
  return options;
}

TEST(ResectionTest, RecoversTheTruePoseWithoutNoiseToNumericalPrecision) {
  const FacadeScene scene = SimulateFacadeScene(NoiseFree());
  const auto points = ById(scene.control_points);
  for (const SimulatedImage& image : scene.images) {
    const ResectionResult r =
        ResectImage(image.name, OfImage(scene, image.name), points, scene.camera, {});
    ASSERT_EQ(r.status, SolveStatus::kOk) << r.message;
    EXPECT_LT((r.world_from_cam.translation - image.world_from_cam.translation).norm(), 1e-7);
    EXPECT_LT(GeodesicAngleRad(r.world_from_cam.rotation, image.world_from_cam.rotation), 1e-9);
    EXPECT_LT(r.rms_reprojection_px, 1e-6);
    EXPECT_EQ(r.num_rejected, 0);
  }
}

TEST(ResectionTest, NormalisedPoseErrorsFollowChiSquaredWithSixDegrees) {
  // 300 independent trials: e^T C^-1 e must have mean 6 and variance 12 (chi2, 6 dof), and 95 %
  // of them must fall below the 95 % quantile 12.59.
  FacadeSceneOptions options;
  options.num_blunders = 0;
  options.num_images = 3;
  options.pixel_sigma_px = 0.8;
  options.control_sigma_m = 0.0;
  std::vector<double> values;
  for (std::uint32_t seed = 1; seed <= 100; ++seed) {
    options.seed = seed;
    const FacadeScene scene = SimulateFacadeScene(options);
    const auto points = ById(scene.control_points);
    for (const SimulatedImage& image : scene.images) {
      ResectionOptions resection;
      resection.outlier_alpha = 1e-9;  // no false rejections of pure noise
      const ResectionResult r =
          ResectImage(image.name, OfImage(scene, image.name), points, scene.camera, resection);
      ASSERT_EQ(r.status, SolveStatus::kOk) << r.message;
      values.push_back(
          MahalanobisSquared(PoseError(image.world_from_cam, r.world_from_cam), r.covariance));
    }
  }
  double mean = 0.0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  double variance = 0.0;
  for (double v : values) variance += (v - mean) * (v - mean);
  variance /= static_cast<double>(values.size() - 1);
  const double below = static_cast<double>(std::count_if(values.begin(), values.end(),
                                                         [](double v) { return v < 12.592; })) /
                       static_cast<double>(values.size());
  // Standard error of the mean of 300 chi2_6 values: sqrt(12/300) = 0.2; allow 3.5 of them.
  EXPECT_NEAR(mean, 6.0, 0.7);
  EXPECT_NEAR(variance, 12.0, 5.0);
  EXPECT_NEAR(below, 0.95, 0.04);
}

TEST(ResectionTest, SigmaZeroIsNearOneForCorrectlyWeightedNoise) {
  FacadeSceneOptions options;
  options.num_blunders = 0;
  options.num_images = 10;
  options.pixel_sigma_px = 1.5;
  options.control_sigma_m = 0.0;
  options.seed = 5;
  const FacadeScene scene = SimulateFacadeScene(options);
  const auto points = ById(scene.control_points);
  double sum = 0.0;
  for (const SimulatedImage& image : scene.images) {
    const ResectionResult r =
        ResectImage(image.name, OfImage(scene, image.name), points, scene.camera, {});
    ASSERT_EQ(r.status, SolveStatus::kOk);
    EXPECT_GE(r.redundancy, 10);
    sum += r.sigma0;
  }
  EXPECT_NEAR(sum / 10.0, 1.0, 0.15);
}

TEST(ResectionTest, RejectsEveryBlunderAndReportsIt) {
  FacadeSceneOptions options;
  options.num_images = 8;
  options.num_blunders = 12;
  options.seed = 17;
  const FacadeScene scene = SimulateFacadeScene(options);
  const auto points = ById(scene.control_points);
  std::set<std::pair<std::string, std::string>> blunders;
  for (size_t i : scene.blunder_indices) {
    blunders.insert({scene.observations[i].image_name, scene.observations[i].point_id});
  }
  int rejected_blunders = 0;
  int false_rejections = 0;
  for (const SimulatedImage& image : scene.images) {
    const ResectionResult r =
        ResectImage(image.name, OfImage(scene, image.name), points, scene.camera, {});
    ASSERT_EQ(r.status, SolveStatus::kOk) << r.message;
    for (const ObservationResidual& residual : r.residuals) {
      const bool is_blunder = blunders.count({residual.image_name, residual.point_id}) != 0;
      if (residual.rejected) {
        EXPECT_FALSE(residual.reason.empty());
        (is_blunder ? rejected_blunders : false_rejections) += 1;
      }
    }
    // The pose is as good as without the blunders.
    EXPECT_LT((r.world_from_cam.translation - image.world_from_cam.translation).norm(), 0.05);
  }
  EXPECT_EQ(rejected_blunders, 12);
  EXPECT_LE(false_rejections, 1);
}

TEST(ResectionTest, AgreesWithOpenCvSolvePnpOnTheSameData) {
  FacadeSceneOptions options;
  options.num_blunders = 0;
  options.control_sigma_m = 0.0;
  options.num_images = 4;
  options.seed = 3;
  const FacadeScene scene = SimulateFacadeScene(options);
  const auto points = ById(scene.control_points);
  const CameraIntrinsics& c = scene.camera;
  const cv::Matx33d k(c.fx_px, 0, c.cx_px, 0, c.fy_px, c.cy_px, 0, 0, 1);
  const std::vector<double> distortion = {c.k1, c.k2, c.p1, c.p2, c.k3};
  for (const SimulatedImage& image : scene.images) {
    const auto observations = OfImage(scene, image.name);
    ResectionOptions resection;
    resection.outlier_alpha = 1e-12;
    const ResectionResult r = ResectImage(image.name, observations, points, c, resection);
    ASSERT_EQ(r.status, SolveStatus::kOk);
    std::vector<cv::Point3d> object;
    std::vector<cv::Point2d> pixels;
    for (const ImageObservation& o : observations) {
      const Eigen::Vector3d& x = points.at(o.point_id).point_in_world_m;
      object.emplace_back(x.x(), x.y(), x.z());
      pixels.emplace_back(o.pixel_px.x(), o.pixel_px.y());
    }
    cv::Mat rvec;
    cv::Mat tvec;
    ASSERT_TRUE(
        cv::solvePnP(object, pixels, k, distortion, rvec, tvec, false, cv::SOLVEPNP_ITERATIVE));
    cv::solvePnPRefineLM(
        object, pixels, k, distortion, rvec, tvec,
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-15));
    const Rigid3d cam_from_world(
        QuaternionFromRotationVector({rvec.at<double>(0), rvec.at<double>(1), rvec.at<double>(2)}),
        Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2)));
    const Rigid3d opencv_world_from_cam = cam_from_world.Inverse();
    // Both minimise the same unweighted reprojection error: the same optimum.
    EXPECT_LT((opencv_world_from_cam.translation - r.world_from_cam.translation).norm(), 1e-5);
    EXPECT_LT(GeodesicAngleRad(opencv_world_from_cam.rotation, r.world_from_cam.rotation), 1e-7);
  }
}

TEST(ResectionTest, TooFewPointsFailsClearlyWhileOtherImagesStillSolve) {
  const FacadeScene scene = SimulateFacadeScene(NoiseFree());
  const auto points = ById(scene.control_points);
  auto few = OfImage(scene, scene.images[0].name);
  few.resize(4);
  const ResectionResult bad = ResectImage(scene.images[0].name, few, points, scene.camera, {});
  EXPECT_EQ(bad.status, SolveStatus::kTooFewPoints);
  EXPECT_NE(bad.message.find("at least 6"), std::string::npos) << bad.message;
  EXPECT_EQ(bad.residuals.size(), 4u);  // every observation is still reported
  const ResectionResult good = ResectImage(
      scene.images[1].name, OfImage(scene, scene.images[1].name), points, scene.camera, {});
  EXPECT_EQ(good.status, SolveStatus::kOk);
}

TEST(ResectionTest, CollinearPointsAreDegenerate) {
  CameraIntrinsics camera = FacadeSceneOptions::DefaultCamera();
  std::map<std::string, ControlPoint> points;
  std::vector<ImageObservation> observations;
  const Rigid3d world_from_cam(RotX(-kPi / 2), Eigen::Vector3d(0, -10, 1.5));
  const Rigid3d cam_from_world = world_from_cam.Inverse();
  for (int i = 0; i < 10; ++i) {
    ControlPoint p;
    p.id = "L" + std::to_string(i);
    p.point_in_world_m = Eigen::Vector3d(-4.0 + i, 0.0, 2.0);  // all on one line
    points[p.id] = p;
    const Eigen::Vector3d in_cam = cam_from_world * p.point_in_world_m;
    ImageObservation o;
    o.image_name = "line.jpg";
    o.point_id = p.id;
    ASSERT_TRUE(ProjectPointInCam(camera.ToParams().data(), in_cam.data(), o.pixel_px.data()));
    observations.push_back(o);
  }
  const ResectionResult r = ResectImage("line.jpg", observations, points, camera, {});
  EXPECT_EQ(r.status, SolveStatus::kDegenerate);
  EXPECT_NE(r.message.find("collinear"), std::string::npos);
}

TEST(ResectionTest, UnknownPointsAreCountedNotUsed) {
  const FacadeScene scene = SimulateFacadeScene(NoiseFree());
  const auto points = ById(scene.control_points);
  auto observations = OfImage(scene, scene.images[0].name);
  ImageObservation tie = observations.front();
  tie.point_id = "TIE_1";
  observations.push_back(tie);
  const ResectionResult r =
      ResectImage(scene.images[0].name, observations, points, scene.camera, {});
  EXPECT_EQ(r.status, SolveStatus::kOk);
  EXPECT_EQ(r.num_unknown_points, 1);
  EXPECT_EQ(r.num_observations, static_cast<int>(observations.size()) - 1);
}

TEST(ResectionTest, InvalidOptionsThrowNamingTheField) {
  ResectionOptions options;
  options.robust_loss = "tukey";
  EXPECT_THROW(
      {
        try {
          options.Check();
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("robust_loss"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  options = {};
  options.min_points = 3;
  EXPECT_THROW(options.Check(), std::invalid_argument);
}

TEST(ResectionTest, SurveySigmaLowersTheWeightOfUncertainPoints) {
  // A point surveyed with a 20 cm sigma barely moves the pose when it is off by 10 cm.
  FacadeSceneOptions options = NoiseFree();
  const FacadeScene scene = SimulateFacadeScene(options);
  auto points = ById(scene.control_points);
  const auto observations = OfImage(scene, scene.images[0].name);
  ControlPoint& moved = points.at(observations.front().point_id);
  moved.point_in_world_m += Eigen::Vector3d(0.1, 0.0, 0.1);
  ResectionOptions resection;
  resection.max_rejections = 0;  // keep the shifted point in
  const double error_exact = [&] {
    const ResectionResult r =
        ResectImage(scene.images[0].name, observations, points, scene.camera, resection);
    return (r.world_from_cam.translation - scene.images[0].world_from_cam.translation).norm();
  }();
  moved.has_sigma = true;
  moved.sigma_in_world_m = Eigen::Vector3d::Constant(0.2);
  for (auto& [id, p] : points) {
    if (id != moved.id) {
      p.has_sigma = true;
      p.sigma_in_world_m = Eigen::Vector3d::Constant(1e-4);
    }
  }
  const ResectionResult r =
      ResectImage(scene.images[0].name, observations, points, scene.camera, resection);
  const double error_weighted =
      (r.world_from_cam.translation - scene.images[0].world_from_cam.translation).norm();
  EXPECT_LT(error_weighted, 0.2 * error_exact);
}

}  // namespace
}  // namespace boresight
