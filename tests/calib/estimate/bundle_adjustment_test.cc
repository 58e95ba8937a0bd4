// Bundle adjustment on simulated façades: exact recovery, self-calibration, check points,
// honest covariance, blunder rejection and a clear failure without a datum.
#include "calib/estimate/bundle_adjustment.h"

#include <map>

#include <gtest/gtest.h>

#include "calib/estimate/resection.h"
#include "calib/geometry/rotation.h"
#include "calib/sim/facade_scene.h"

namespace boresight {
namespace {

// Resects every image, then builds the adjustment input from the resected poses.
BundleAdjustmentInput InputFromScene(const FacadeScene& scene, const CameraIntrinsics& camera) {
  BundleAdjustmentInput input;
  input.camera = camera;
  for (const ControlPoint& p : scene.control_points) input.control_points[p.id] = p;
  input.observations = scene.observations;
  for (const SimulatedImage& image : scene.images) {
    std::vector<ImageObservation> own;
    for (const ImageObservation& o : scene.observations) {
      if (o.image_name == image.name) own.push_back(o);
    }
    const ResectionResult r = ResectImage(image.name, own, input.control_points, camera, {});
    EXPECT_EQ(r.status, SolveStatus::kOk) << r.message;
    input.images.push_back({image.name, r.world_from_cam});
  }
  return input;
}

const SimulatedImage& TruthOf(const FacadeScene& scene, const std::string& name) {
  for (const SimulatedImage& image : scene.images) {
    if (image.name == name) return image;
  }
  throw std::runtime_error("no image " + name);
}

TEST(BundleAdjustmentTest, RecoversTruthWithoutNoise) {
  FacadeSceneOptions options;
  options.pixel_sigma_px = 0.0;
  options.control_sigma_m = 0.0;
  options.num_blunders = 0;
  options.num_images = 10;
  const FacadeScene scene = SimulateFacadeScene(options);
  BundleAdjustmentOptions ba;
  ba.control_point_mode = "fixed";
  const BundleAdjustmentResult r = RunBundleAdjustment(InputFromScene(scene, scene.camera), ba);
  ASSERT_TRUE(r.success) << r.message;
  for (const BundleImageResult& image : r.images) {
    const SimulatedImage& truth = TruthOf(scene, image.name);
    EXPECT_LT((image.world_from_cam.translation - truth.world_from_cam.translation).norm(), 1e-7);
    EXPECT_LT(GeodesicAngleRad(image.world_from_cam.rotation, truth.world_from_cam.rotation), 1e-9);
  }
}

TEST(BundleAdjustmentTest, SelfCalibrationRecoversFocalPrincipalPointAndDistortion) {
  FacadeSceneOptions options;
  options.num_blunders = 0;
  options.num_images = 30;
  options.num_control_points = 60;
  options.pixel_sigma_px = 0.3;
  options.max_roll_deg = 45.0;  // rolled views decorrelate the principal point
  options.seed = 8;
  const FacadeScene scene = SimulateFacadeScene(options);
  CameraIntrinsics start = scene.camera;
  start.fx_px *= 1.02;
  start.fy_px *= 1.02;
  start.cx_px += 12.0;
  start.cy_px -= 9.0;
  start.k1 = 0.0;
  start.k2 = 0.0;
  BundleAdjustmentOptions ba;
  ba.self_calibrate = {"f", "cx", "cy", "k1", "k2"};
  const BundleAdjustmentResult r = RunBundleAdjustment(InputFromScene(scene, start), ba);
  ASSERT_TRUE(r.success) << r.message;
  const auto near_in_sigmas = [](double estimate, double truth, double sigma) {
    EXPECT_GT(sigma, 0.0);
    EXPECT_LT(std::abs(estimate - truth), 4.0 * sigma) << estimate << " vs " << truth;
  };
  near_in_sigmas(r.camera.fx_px, scene.camera.fx_px, r.camera_block_sigma[kBundleFocal]);
  near_in_sigmas(r.camera.cx_px, scene.camera.cx_px, r.camera_block_sigma[kBundleCx]);
  near_in_sigmas(r.camera.cy_px, scene.camera.cy_px, r.camera_block_sigma[kBundleCy]);
  near_in_sigmas(r.camera.k1, scene.camera.k1, r.camera_block_sigma[kBundleK1]);
  near_in_sigmas(r.camera.k2, scene.camera.k2, r.camera_block_sigma[kBundleK2]);
  EXPECT_EQ(r.camera_block_sigma[kBundleAspect], 0.0);  // held fixed
  EXPECT_DOUBLE_EQ(r.camera.fy_px / r.camera.fx_px, 1.0);
  // k1 and k2 are strongly (negatively) correlated, as they always are.
  EXPECT_LT(r.camera_correlation(kBundleK1, kBundleK2), -0.5);
  EXPECT_DOUBLE_EQ(r.camera_correlation(kBundleFocal, kBundleFocal), 1.0);
  EXPECT_NEAR(r.sigma0, 1.0, 0.1);
}

TEST(BundleAdjustmentTest, CheckPointsAreEstimatedFromTheImagesAndCompared) {
  FacadeSceneOptions options;
  options.num_blunders = 0;
  options.num_images = 20;
  options.seed = 4;
  const FacadeScene scene = SimulateFacadeScene(options);
  BundleAdjustmentOptions ba;
  ba.free_points = {"CP001", "CP010", "CP020"};
  const BundleAdjustmentResult r = RunBundleAdjustment(InputFromScene(scene, scene.camera), ba);
  ASSERT_TRUE(r.success) << r.message;
  int checked = 0;
  for (const BundlePointResult& p : r.points) {
    if (p.role != "free") continue;
    ++checked;
    const Eigen::Vector3d error = p.point_in_world_m - scene.true_points_in_world_m.at(p.id);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_GT(p.sigma_in_world_m[axis], 0.0);
      EXPECT_LT(std::abs(error[axis]), 4.5 * p.sigma_in_world_m[axis]) << p.id;
    }
  }
  EXPECT_EQ(checked, 3);
}

TEST(BundleAdjustmentTest, PoseCovarianceIsHonestOverTrials) {
  // Mean of e^T C^-1 e over the images of several scenes must be near 6.
  double sum = 0.0;
  int count = 0;
  for (std::uint32_t seed = 20; seed < 30; ++seed) {
    FacadeSceneOptions options;
    options.num_blunders = 0;
    options.num_images = 12;
    options.seed = seed;
    const FacadeScene scene = SimulateFacadeScene(options);
    const BundleAdjustmentResult r = RunBundleAdjustment(InputFromScene(scene, scene.camera), {});
    ASSERT_TRUE(r.success) << r.message;
    for (const BundleImageResult& image : r.images) {
      const SimulatedImage& truth = TruthOf(scene, image.name);
      sum += MahalanobisSquared(PoseError(truth.world_from_cam, image.world_from_cam),
                                image.covariance);
      ++count;
    }
  }
  // 120 poses (correlated through the shared points): the mean of chi2_6 within ~3 s.e.
  EXPECT_NEAR(sum / count, 6.0, 1.5);
}

TEST(BundleAdjustmentTest, RejectsBlundersAndReportsThem) {
  FacadeSceneOptions options;
  options.num_blunders = 10;
  options.num_images = 15;
  options.seed = 12;
  const FacadeScene scene = SimulateFacadeScene(options);
  const BundleAdjustmentResult r = RunBundleAdjustment(InputFromScene(scene, scene.camera), {});
  ASSERT_TRUE(r.success) << r.message;
  std::set<std::pair<std::string, std::string>> blunders;
  for (size_t i : scene.blunder_indices) {
    blunders.insert({scene.observations[i].image_name, scene.observations[i].point_id});
  }
  int found = 0;
  for (const ObservationResidual& residual : r.residuals) {
    if (residual.rejected) {
      EXPECT_TRUE(blunders.count({residual.image_name, residual.point_id}) != 0)
          << residual.image_name << " " << residual.point_id;
      EXPECT_FALSE(residual.reason.empty());
      ++found;
    }
  }
  EXPECT_EQ(found, 10);
  EXPECT_EQ(r.num_rejected, 10);
}

TEST(BundleAdjustmentTest, TiePointsAreTriangulatedAndAdjusted) {
  FacadeSceneOptions options;
  options.num_blunders = 0;
  options.num_images = 10;
  options.seed = 6;
  options.control_sigma_m = 0.0;
  const FacadeScene scene = SimulateFacadeScene(options);
  BundleAdjustmentInput input = InputFromScene(scene, scene.camera);
  // Turn two control points into tie points: drop them from the control list.
  input.control_points.erase("CP005");
  input.control_points.erase("CP015");
  const BundleAdjustmentResult r = RunBundleAdjustment(input, {});
  ASSERT_TRUE(r.success) << r.message;
  int ties = 0;
  for (const BundlePointResult& p : r.points) {
    if (p.role != "tie") continue;
    ++ties;
    EXPECT_LT((p.point_in_world_m - scene.true_points_in_world_m.at(p.id)).norm(), 0.05);
  }
  EXPECT_EQ(ties, 2);
}

TEST(BundleAdjustmentTest, WithoutDatumItFailsClearly) {
  FacadeSceneOptions options;
  options.num_images = 4;
  const FacadeScene scene = SimulateFacadeScene(options);
  BundleAdjustmentOptions ba;
  ba.control_point_mode = "free";
  const BundleAdjustmentResult r = RunBundleAdjustment(InputFromScene(scene, scene.camera), ba);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("datum"), std::string::npos) << r.message;
}

TEST(BundleAdjustmentTest, UnknownSelfCalibrationTermIsRejected) {
  BundleAdjustmentOptions ba;
  ba.self_calibrate = {"f", "k4"};
  try {
    ba.Check();
    FAIL() << "k4 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'k4'"), std::string::npos);
  }
}

}  // namespace
}  // namespace boresight
