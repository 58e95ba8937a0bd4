// Error-state helpers: injection round trip, and the accumulated epoch transition equal to the
// product of the per-sample transition matrices.
#include "calib/imu/filter_state.h"

#include <random>

#include <gtest/gtest.h>

#include "calib/geometry/rotation.h"

namespace boresight {
namespace {

using Matrix15 = Eigen::Matrix<double, kNavigationStateSize, kNavigationStateSize>;
using Vector15 = Eigen::Matrix<double, kNavigationStateSize, 1>;

TEST(FilterStateTest, InjectAndErrorBetweenAreInverse) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  NominalState base;
  base.ned_from_imu = Eigen::Quaterniond(NedFromBody({1.0, 0.3, -0.4}));
  Vector15 delta;
  for (int k = 0; k < kNavigationStateSize; ++k) delta[k] = u(rng);
  const NominalState moved = InjectError<kNavigationStateSize>(base, delta);
  EXPECT_LT((ErrorBetween<kNavigationStateSize>(moved, base) - delta).norm(), 1e-12);
  // The attitude error is applied on the NED side: moved = Exp(delta) * base.
  const Eigen::Quaterniond expected =
      QuaternionFromRotationVector(delta.head<3>()) * base.ned_from_imu;
  EXPECT_LT(GeodesicAngleRad(moved.ned_from_imu, expected), 1e-12);
}

TEST(FilterStateTest, AccumulatedTransitionIsTheProductOfSteps) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ErrorTransition transition;
  Matrix15 product = Matrix15::Identity();
  for (int step = 0; step < 7; ++step) {
    const double dt = 0.005 * (1.0 + 0.1 * step);
    const Eigen::Matrix3d r = NedFromBody({u(rng), 0.5 * u(rng), 0.5 * u(rng)});
    const Eigen::Vector3d f(u(rng), u(rng), -9.8 + u(rng));
    transition.AddStep(dt, r, f);
    Matrix15 phi = Matrix15::Identity();
    phi.block<3, 3>(kAttitudeErrorIndex, kGyroBiasErrorIndex) = -dt * r;
    phi.block<3, 3>(kVelocityErrorIndex, kAttitudeErrorIndex) = -dt * CrossMatrix(f);
    phi.block<3, 3>(kVelocityErrorIndex, kAccelBiasErrorIndex) = -dt * r;
    phi.block<3, 3>(kPositionErrorIndex, kVelocityErrorIndex) = dt * Eigen::Matrix3d::Identity();
    product = phi * product;
  }
  EXPECT_LT((transition.Dense<kNavigationStateSize>() - product).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((transition.Dense<kAttitudeStateSize>() -
             product.topLeftCorner<kAttitudeStateSize, kAttitudeStateSize>())
                .cwiseAbs()
                .maxCoeff(),
            1e-14);
}

TEST(FilterStateTest, CrossMatrixIsTheCrossProduct) {
  const Eigen::Vector3d a(1.0, -2.0, 0.5);
  const Eigen::Vector3d b(0.3, 0.7, -1.1);
  EXPECT_LT((CrossMatrix(a) * b - a.cross(b)).norm(), 1e-15);
}

}  // namespace
}  // namespace boresight
