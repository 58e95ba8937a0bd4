// Proves the rotation conventions of docs/conventions.md with known values and round trips.
#include "calib/geometry/rotation.h"

#include <random>

#include <gtest/gtest.h>

#include "calib/geometry/angles.h"

namespace boresight {
namespace {

constexpr double kTight = 1e-12;

Eigen::Vector3d Ned(double north, double east, double down) { return {north, east, down}; }

TEST(RotationTest, ElementaryRotationsAreRightHanded) {
  // +90 deg about z takes x onto y; about x takes y onto z; about y takes z onto x.
  EXPECT_TRUE(RotZ(kPi / 2).col(0).isApprox(Eigen::Vector3d::UnitY(), kTight));
  EXPECT_TRUE(RotX(kPi / 2).col(1).isApprox(Eigen::Vector3d::UnitZ(), kTight));
  EXPECT_TRUE(RotY(kPi / 2).col(2).isApprox(Eigen::Vector3d::UnitX(), kTight));
}

TEST(RotationTest, YawTurnsTheNoseFromNorthTowardsEast) {
  const Eigen::Matrix3d ned_from_imu = NedFromBody({RadFromDeg(90.0), 0.0, 0.0});
  // The box's x axis (forward) now points east.
  EXPECT_TRUE((ned_from_imu * Eigen::Vector3d::UnitX()).isApprox(Ned(0, 1, 0), kTight));
}

TEST(RotationTest, PositivePitchRaisesTheNose) {
  const Eigen::Matrix3d ned_from_imu = NedFromBody({0.0, RadFromDeg(30.0), 0.0});
  const Eigen::Vector3d nose_in_ned = ned_from_imu * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(nose_in_ned.z(), -0.5, kTight);  // up is -down
  EXPECT_NEAR(nose_in_ned.x(), std::sqrt(3.0) / 2.0, kTight);
}

TEST(RotationTest, PositiveRollLowersTheRightSide) {
  const Eigen::Matrix3d ned_from_imu = NedFromBody({0.0, 0.0, RadFromDeg(30.0)});
  const Eigen::Vector3d right_in_ned = ned_from_imu * Eigen::Vector3d::UnitY();
  EXPECT_NEAR(right_in_ned.z(), 0.5, kTight);  // the right wing goes down
}

TEST(RotationTest, YawPitchRollIsIntrinsicZyx) {
  const YawPitchRoll angles{0.3, -0.2, 0.1};
  const Eigen::Matrix3d expected =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()).toRotationMatrix() *
      Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_TRUE(NedFromBody(angles).isApprox(expected, kTight));
}

TEST(RotationTest, LevelCameraLookingNorthHasZeroAngles) {
  // cam z (optical axis) north, cam x (right) east, cam y (down) down.
  Eigen::Matrix3d ned_from_cam;
  ned_from_cam.col(0) = Ned(0, 1, 0);
  ned_from_cam.col(1) = Ned(0, 0, 1);
  ned_from_cam.col(2) = Ned(1, 0, 0);
  // Nominal hot-shoe mounting: cam x = imu y, cam y = imu z, cam z = imu x.
  Eigen::Matrix3d cam_from_imu_nominal;
  cam_from_imu_nominal.row(0) = Eigen::Vector3d::UnitY().transpose();
  cam_from_imu_nominal.row(1) = Eigen::Vector3d::UnitZ().transpose();
  cam_from_imu_nominal.row(2) = Eigen::Vector3d::UnitX().transpose();
  const YawPitchRoll angles = YawPitchRollFromNedFromBody(ned_from_cam * cam_from_imu_nominal);
  EXPECT_NEAR(angles.yaw_rad, 0.0, kTight);
  EXPECT_NEAR(angles.pitch_rad, 0.0, kTight);
  EXPECT_NEAR(angles.roll_rad, 0.0, kTight);
}

TEST(RotationTest, CameraLookingEastAndDownHasYaw90PitchMinus45) {
  const Eigen::Matrix3d ned_from_body = NedFromBody({RadFromDeg(90.0), RadFromDeg(-45.0), 0.0});
  const Eigen::Vector3d forward_in_ned = ned_from_body * Eigen::Vector3d::UnitX();
  EXPECT_TRUE(forward_in_ned.isApprox(Ned(0, 1, 1).normalized(), kTight));
  const YawPitchRoll back = YawPitchRollFromNedFromBody(ned_from_body);
  EXPECT_NEAR(DegFromRad(back.yaw_rad), 90.0, 1e-10);
  EXPECT_NEAR(DegFromRad(back.pitch_rad), -45.0, 1e-10);
}

TEST(RotationTest, YawPitchRollRoundTripOverRandomAngles) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> yaw(0.0, 2.0 * kPi);
  std::uniform_real_distribution<double> pitch(-kPi / 2 + 1e-3, kPi / 2 - 1e-3);
  std::uniform_real_distribution<double> roll(-kPi + 1e-9, kPi);
  for (int i = 0; i < 2000; ++i) {
    const YawPitchRoll in{yaw(rng), pitch(rng), roll(rng)};
    const YawPitchRoll out = YawPitchRollFromNedFromBody(NedFromBody(in));
    EXPECT_NEAR(WrapToPiRad(out.yaw_rad - in.yaw_rad), 0.0, 1e-9);
    EXPECT_NEAR(out.pitch_rad, in.pitch_rad, 1e-9);
    EXPECT_NEAR(WrapToPiRad(out.roll_rad - in.roll_rad), 0.0, 1e-9);
    EXPECT_GE(out.yaw_rad, 0.0);
    EXPECT_LT(out.yaw_rad, 2.0 * kPi);
  }
}

TEST(RotationTest, YawPitchRollOfRandomMatricesRebuildsThem) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Matrix3d r = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng))
                                  .normalized()
                                  .toRotationMatrix();
    const YawPitchRoll angles = YawPitchRollFromNedFromBody(r);
    EXPECT_GE(angles.pitch_rad, -kPi / 2);
    EXPECT_LE(angles.pitch_rad, kPi / 2);
    EXPECT_GT(angles.roll_rad, -kPi);
    EXPECT_LE(angles.roll_rad, kPi);
    EXPECT_TRUE(NedFromBody(angles).isApprox(r, 1e-9));
  }
}

TEST(RotationTest, GimbalLockPutsTheTurnInYaw) {
  const Eigen::Matrix3d r = NedFromBody({0.4, kPi / 2, 0.0});
  const YawPitchRoll angles = YawPitchRollFromNedFromBody(r);
  EXPECT_NEAR(angles.pitch_rad, kPi / 2, 1e-7);
  EXPECT_EQ(angles.roll_rad, 0.0);
  EXPECT_TRUE(NedFromBody(angles).isApprox(r, 1e-7));
}

TEST(RotationTest, OmegaPhiKappaIsRxRyRz) {
  const OmegaPhiKappa angles{0.1, 0.2, 0.3};
  EXPECT_TRUE(WorldFromCamPhoto(angles).isApprox(RotX(0.1) * RotY(0.2) * RotZ(0.3), kTight));
}

TEST(RotationTest, NadirCameraWithImageTopNorthHasZeroOmegaPhiKappa) {
  // In ENU, a nadir photo with its top edge to the north: cam x east, cam y (down the image)
  // south, cam z (optical axis) down. cam_photo is then aligned with ENU.
  Eigen::Matrix3d enu_from_cam;
  enu_from_cam.col(0) = Eigen::Vector3d(1, 0, 0);
  enu_from_cam.col(1) = Eigen::Vector3d(0, -1, 0);
  enu_from_cam.col(2) = Eigen::Vector3d(0, 0, -1);
  const OmegaPhiKappa opk = OmegaPhiKappaFromWorldFromCamPhoto(enu_from_cam * CamPhotoFromCam());
  EXPECT_NEAR(opk.omega_rad, 0.0, kTight);
  EXPECT_NEAR(opk.phi_rad, 0.0, kTight);
  EXPECT_NEAR(opk.kappa_rad, 0.0, kTight);
}

TEST(RotationTest, OmegaPhiKappaRoundTripOverRandomMatrices) {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Matrix3d r = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng))
                                  .normalized()
                                  .toRotationMatrix();
    const OmegaPhiKappa opk = OmegaPhiKappaFromWorldFromCamPhoto(r);
    EXPECT_GE(opk.phi_rad, -kPi / 2);
    EXPECT_LE(opk.phi_rad, kPi / 2);
    EXPECT_TRUE(WorldFromCamPhoto(opk).isApprox(r, 1e-9));
  }
}

TEST(RotationTest, FixedFrameChangesAreInvolutions) {
  EXPECT_TRUE((EnuFromNed() * EnuFromNed()).isIdentity(kTight));
  EXPECT_TRUE((CamPhotoFromCam() * CamPhotoFromCam()).isIdentity(kTight));
  EXPECT_TRUE(IsRotationMatrix(EnuFromNed()));
  EXPECT_TRUE(IsRotationMatrix(CamPhotoFromCam()));
  // North in NED is (1,0,0); in ENU it is (0,1,0). Down is -up.
  EXPECT_TRUE((EnuFromNed() * Ned(1, 0, 0)).isApprox(Eigen::Vector3d(0, 1, 0), kTight));
  EXPECT_TRUE((EnuFromNed() * Ned(0, 0, 1)).isApprox(Eigen::Vector3d(0, 0, -1), kTight));
}

TEST(RotationTest, RotationVectorRoundTripAndGeodesicAngle) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> component(-1.7, 1.7);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d v(component(rng), component(rng), component(rng));
    if (v.norm() >= kPi) continue;
    const Eigen::Quaterniond q = QuaternionFromRotationVector(v);
    EXPECT_TRUE(RotationVectorFromQuaternion(q).isApprox(v, 1e-10));
    EXPECT_NEAR(GeodesicAngleRad(Eigen::Quaterniond::Identity(), q), v.norm(), 1e-10);
  }
  // The short way round: a 350 deg turn is 10 deg away.
  const Eigen::Quaterniond q(Eigen::AngleAxisd(RadFromDeg(350.0), Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(DegFromRad(GeodesicAngleRad(Eigen::Quaterniond::Identity(), q)), 10.0, 1e-9);
  EXPECT_NEAR(RotationVectorFromQuaternion(QuaternionFromRotationVector({1e-14, 0, 0})).x(), 1e-14,
              1e-20);
}

TEST(AnglesTest, WrappingRanges) {
  EXPECT_DOUBLE_EQ(WrapTo180Deg(180.0), 180.0);
  EXPECT_DOUBLE_EQ(WrapTo180Deg(-180.0), 180.0);
  EXPECT_DOUBLE_EQ(WrapTo180Deg(190.0), -170.0);
  EXPECT_DOUBLE_EQ(WrapTo180Deg(-190.0), 170.0);
  EXPECT_DOUBLE_EQ(WrapTo180Deg(720.0 + 5.0), 5.0);
  EXPECT_DOUBLE_EQ(WrapTo360Deg(-10.0), 350.0);
  EXPECT_DOUBLE_EQ(WrapTo360Deg(360.0), 0.0);
  EXPECT_LT(WrapTo360Deg(-1e-17), 360.0);
  EXPECT_NEAR(WrapToPiRad(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapTo2PiRad(-kPi / 2), 1.5 * kPi, 1e-12);
  EXPECT_DOUBLE_EQ(RadFromDeg(180.0), kPi);
  EXPECT_DOUBLE_EQ(DegFromRad(kPi / 2), 90.0);
}

}  // namespace
}  // namespace boresight
