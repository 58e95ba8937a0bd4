// AttitudeSeries: slerp with known values, linear sigma, time offset, bad input.
#include "calib/imu/attitude_series.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "calib/geometry/angles.h"
#include "calib/geometry/rotation.h"

namespace boresight {
namespace {

AttitudeSample Sample(double t_log_s, double yaw_deg, double sigma_deg) {
  AttitudeSample sample;
  sample.t_log_s = t_log_s;
  sample.ned_from_imu = Eigen::Quaterniond(NedFromBody({RadFromDeg(yaw_deg), 0.0, 0.0}));
  sample.attitude_covariance_in_ned_rad2 =
      Eigen::Vector3d::Constant(std::pow(RadFromDeg(sigma_deg), 2)).asDiagonal();
  sample.gyro_bias_in_imu_rad_s = Eigen::Vector3d(t_log_s, 0.0, 0.0);
  return sample;
}

TEST(AttitudeSeriesTest, SlerpsYawAndInterpolatesSigmaLinearly) {
  AttitudeSeries series;
  series.Append(Sample(10.0, 10.0, 1.0));
  series.Append(Sample(12.0, 50.0, 3.0));
  const AttitudeSample mid = series.At(10.5);
  EXPECT_DOUBLE_EQ(mid.t_log_s, 10.5);
  const YawPitchRoll angles = YawPitchRollFromNedFromBody(mid.ned_from_imu.toRotationMatrix());
  EXPECT_NEAR(DegFromRad(angles.yaw_rad), 20.0, 1e-10);  // a quarter of the way
  EXPECT_NEAR(DegFromRad(mid.SigmaInNedRad().x()), 1.5, 1e-10);
  EXPECT_NEAR(DegFromRad(mid.SigmaInNedRad().z()), 1.5, 1e-10);
  EXPECT_NEAR(mid.attitude_covariance_in_ned_rad2(0, 1), 0.0, 1e-18);
  EXPECT_NEAR(mid.gyro_bias_in_imu_rad_s.x(), 10.5, 1e-12);
}

TEST(AttitudeSeriesTest, TimeOffsetShiftsTheQueryTime) {
  AttitudeSeries series;
  series.Append(Sample(0.0, 0.0, 1.0));
  series.Append(Sample(1.0, 90.0, 1.0));
  // t_exposure = t_event + offset: event at 0.25 s with +0.25 s offset reads the attitude at 0.5.
  const AttitudeSample shifted = series.At(0.25, 0.25);
  EXPECT_DOUBLE_EQ(shifted.t_log_s, 0.5);
  const YawPitchRoll angles = YawPitchRollFromNedFromBody(shifted.ned_from_imu.toRotationMatrix());
  EXPECT_NEAR(DegFromRad(angles.yaw_rad), 45.0, 1e-10);
  EXPECT_TRUE(series.Covers(0.9, 0.1));
  EXPECT_FALSE(series.Covers(0.9, 0.2));
  EXPECT_THROW((void)series.At(0.9, 0.2), std::out_of_range);
}

TEST(AttitudeSeriesTest, TakesTheShortArcAcrossNorth) {
  AttitudeSeries series;
  series.Append(Sample(0.0, 350.0, 1.0));
  AttitudeSample b = Sample(1.0, 10.0, 1.0);
  b.ned_from_imu.coeffs() *= -1.0;  // same rotation, other hemisphere of the quaternion sphere
  series.Append(b);
  const YawPitchRoll angles =
      YawPitchRollFromNedFromBody(series.At(0.5).ned_from_imu.toRotationMatrix());
  EXPECT_NEAR(WrapTo180Deg(DegFromRad(angles.yaw_rad)), 0.0, 1e-10);
}

TEST(AttitudeSeriesTest, ExactSampleTimeReturnsTheSample) {
  AttitudeSeries series;
  series.Append(Sample(0.0, 0.0, 1.0));
  series.Append(Sample(1.0, 30.0, 2.0));
  series.Append(Sample(2.0, 60.0, 3.0));
  const AttitudeSample at = series.At(1.0);
  EXPECT_LT(GeodesicAngleRad(at.ned_from_imu, series.samples()[1].ned_from_imu), 1e-15);
  EXPECT_NEAR(DegFromRad(at.SigmaInNedRad().y()), 2.0, 1e-12);
  EXPECT_NEAR(DegFromRad(YawPitchRollFromNedFromBody(series.At(2.0).ned_from_imu.matrix()).yaw_rad),
              60.0, 1e-10);
}

TEST(AttitudeSeriesTest, CorrelationsAreInterpolatedAndStayPositive) {
  AttitudeSample a = Sample(0.0, 0.0, 1.0);
  AttitudeSample b = Sample(1.0, 0.0, 2.0);
  const double s_a = RadFromDeg(1.0);
  const double s_b = RadFromDeg(2.0);
  a.attitude_covariance_in_ned_rad2(0, 1) = a.attitude_covariance_in_ned_rad2(1, 0) =
      0.8 * s_a * s_a;
  b.attitude_covariance_in_ned_rad2(0, 1) = b.attitude_covariance_in_ned_rad2(1, 0) =
      -0.4 * s_b * s_b;
  AttitudeSeries series;
  series.Append(a);
  series.Append(b);
  const Eigen::Matrix3d mid = series.At(0.5).attitude_covariance_in_ned_rad2;
  const double sigma = RadFromDeg(1.5);
  EXPECT_NEAR(mid(0, 1), 0.2 * sigma * sigma, 1e-15);  // correlation (0.8 - 0.4) / 2
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(mid).eigenvalues()(0), 0.0);
}

TEST(AttitudeSeriesTest, UnknownUncertaintyStaysNan) {
  AttitudeSample a = Sample(0.0, 0.0, 1.0);
  a.attitude_covariance_in_ned_rad2.setConstant(std::numeric_limits<double>::quiet_NaN());
  AttitudeSample b = a;
  b.t_log_s = 1.0;
  AttitudeSeries series;
  series.Append(a);
  series.Append(b);
  EXPECT_TRUE(std::isnan(series.At(0.5).SigmaInNedRad().x()));
}

TEST(AttitudeSeriesTest, RejectsBadSamplesAndEmptyQueries) {
  AttitudeSeries series;
  EXPECT_THROW((void)series.At(0.0), std::out_of_range);
  EXPECT_THROW((void)series.start_t_log_s(), std::out_of_range);
  series.Append(Sample(1.0, 0.0, 1.0));
  EXPECT_THROW(series.Append(Sample(1.0, 0.0, 1.0)), std::invalid_argument);
  EXPECT_THROW(series.Append(Sample(0.5, 0.0, 1.0)), std::invalid_argument);
  AttitudeSample zero = Sample(2.0, 0.0, 1.0);
  zero.ned_from_imu.coeffs().setZero();
  EXPECT_THROW(series.Append(zero), std::invalid_argument);
  AttitudeSample not_unit = Sample(3.0, 0.0, 1.0);
  not_unit.ned_from_imu.coeffs() *= 2.0;
  series.Append(not_unit);
  EXPECT_NEAR(series.samples().back().ned_from_imu.norm(), 1.0, 1e-15);
}

}  // namespace
}  // namespace boresight
