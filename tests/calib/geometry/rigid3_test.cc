// Proves the a_from_b naming of Rigid3d and Sim3d: chains cancel, inverses invert.
#include "calib/geometry/rigid3.h"

#include <random>

#include <gtest/gtest.h>

#include "calib/geometry/sim3.h"

namespace boresight {
namespace {

class RandomPoses {
 public:
  explicit RandomPoses(unsigned seed) : rng_(seed) {}
  Rigid3d Pose() {
    return {Eigen::Quaterniond(normal_(rng_), normal_(rng_), normal_(rng_), normal_(rng_)),
            Point() * 10.0};
  }
  Eigen::Vector3d Point() { return {normal_(rng_), normal_(rng_), normal_(rng_)}; }

 private:
  std::mt19937 rng_;
  std::normal_distribution<double> normal_;
};

TEST(Rigid3Test, ChainsCancelOverRandomTransforms) {
  RandomPoses random(1234);
  for (int i = 0; i < 500; ++i) {
    const Rigid3d world_from_imu = random.Pose();
    const Rigid3d imu_from_cam = random.Pose();
    const Eigen::Vector3d point_in_cam = random.Point();
    const Rigid3d world_from_cam = world_from_imu * imu_from_cam;
    EXPECT_TRUE((world_from_cam * point_in_cam)
                    .isApprox(world_from_imu * (imu_from_cam * point_in_cam), 1e-12));
    // cam_from_world * world_from_cam is the identity.
    const Rigid3d identity = world_from_cam.Inverse() * world_from_cam;
    EXPECT_LT(identity.translation.norm(), 1e-12);
    EXPECT_NEAR(std::abs(identity.rotation.w()), 1.0, 1e-12);
    // Matrix form agrees with the operator.
    EXPECT_TRUE((world_from_cam.ToMatrix() * point_in_cam.homogeneous())
                    .isApprox(world_from_cam * point_in_cam, 1e-12));
  }
}

TEST(Rigid3Test, TranslationIsTheOriginOfTheSourceFrame) {
  // The camera centre in world coordinates is world_from_cam * 0.
  const Rigid3d world_from_cam(Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ())),
                               Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE((world_from_cam * Eigen::Vector3d::Zero()).isApprox(Eigen::Vector3d(1, 2, 3)));
  // ...and cam_from_world maps that centre back to the origin.
  EXPECT_LT((world_from_cam.Inverse() * Eigen::Vector3d(1, 2, 3)).norm(), 1e-12);
}

TEST(Sim3Test, ChainsAndInverseOverRandomSimilarities) {
  RandomPoses random(99);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> scale(0.1, 10.0);
  for (int i = 0; i < 300; ++i) {
    const Rigid3d a = random.Pose();
    const Rigid3d b = random.Pose();
    const Sim3d world_from_model(scale(rng), a.rotation, a.translation);
    const Sim3d model_from_other(scale(rng), b.rotation, b.translation);
    const Eigen::Vector3d point = random.Point();
    EXPECT_TRUE(((world_from_model * model_from_other) * point)
                    .isApprox(world_from_model * (model_from_other * point), 1e-10));
    EXPECT_TRUE((world_from_model.Inverse() * (world_from_model * point)).isApprox(point, 1e-10));
    // A camera centre moves like a point; its orientation turns with the rotation only.
    const Rigid3d model_from_cam = random.Pose();
    const Rigid3d world_from_cam = world_from_model.TransformPose(model_from_cam);
    EXPECT_TRUE(
        world_from_cam.translation.isApprox(world_from_model * model_from_cam.translation, 1e-10));
    EXPECT_TRUE(world_from_cam.rotation.toRotationMatrix().isApprox(
        (world_from_model.rotation * model_from_cam.rotation).toRotationMatrix(), 1e-12));
  }
}

}  // namespace
}  // namespace boresight
