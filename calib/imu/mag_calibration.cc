#include "calib/imu/mag_calibration.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

namespace boresight {
namespace {

Eigen::Matrix3d SymmetricFromParameters(const Eigen::Matrix<double, 6, 1>& a) {
  Eigen::Matrix3d m;
  m << a(0), a(3), a(4), a(3), a(1), a(5), a(4), a(5), a(2);
  return m;
}

Eigen::Matrix<double, 6, 1> ParametersFromSymmetric(const Eigen::Matrix3d& m) {
  Eigen::Matrix<double, 6, 1> a;
  a << m(0, 0), m(1, 1), m(2, 2), m(0, 1), m(0, 2), m(1, 2);
  return a;
}

// Smallest eigenvalue of the mean outer product of the unit vectors.
double DirectionCoverage(const std::vector<Eigen::Vector3d>& vectors) {
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  int count = 0;
  for (const Eigen::Vector3d& v : vectors) {
    const double norm = v.norm();
    if (!(norm > 0.0)) continue;
    scatter += (v / norm) * (v / norm).transpose();
    ++count;
  }
  if (count == 0) return 0.0;
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter / count).eigenvalues()(0);
}

double RmsResidual(const std::vector<Eigen::Vector3d>& raw, const Eigen::Vector3d& offset,
                   const Eigen::Matrix3d& soft_iron, double field_strength) {
  double sum_sq = 0.0;
  for (const Eigen::Vector3d& m : raw) {
    const double r = (soft_iron * (m - offset)).norm() - field_strength;
    sum_sq += r * r;
  }
  return std::sqrt(sum_sq / static_cast<double>(raw.size()));
}

}  // namespace

MagCalibration CalibrateMagnetometer(const std::vector<Eigen::Vector3d>& raw_in_imu_gauss,
                                     double field_strength_gauss,
                                     const MagCalibrationOptions& options) {
  if (!(field_strength_gauss > 0.0) || !std::isfinite(field_strength_gauss)) {
    throw std::invalid_argument("CalibrateMagnetometer: field strength must be positive, got " +
                                std::to_string(field_strength_gauss) + " gauss");
  }
  const int n = static_cast<int>(raw_in_imu_gauss.size());
  if (n < options.min_samples || n < 10) {
    throw std::invalid_argument("CalibrateMagnetometer: " + std::to_string(n) +
                                " samples, at least " + std::to_string(options.min_samples) +
                                " needed");
  }
  for (int i = 0; i < n; ++i) {
    if (!raw_in_imu_gauss[i].allFinite()) {
      throw std::invalid_argument("CalibrateMagnetometer: sample " + std::to_string(i) +
                                  " is not finite");
    }
  }
  // Centre and scale for conditioning.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& m : raw_in_imu_gauss) centroid += m;
  centroid /= n;
  double scale = 0.0;
  for (const Eigen::Vector3d& m : raw_in_imu_gauss) scale += (m - centroid).squaredNorm();
  scale = std::sqrt(scale / n);
  if (!(scale > 0.0)) throw std::runtime_error("CalibrateMagnetometer: all samples are equal");

  Eigen::MatrixXd design(n, 10);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d y = (raw_in_imu_gauss[i] - centroid) / scale;
    design.row(i) << y.x() * y.x(), y.y() * y.y(), y.z() * y.z(), 2.0 * y.x() * y.y(),
        2.0 * y.x() * y.z(), 2.0 * y.y() * y.z(), 2.0 * y.x(), 2.0 * y.y(), 2.0 * y.z(), 1.0;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(design, Eigen::ComputeFullV);
  const Eigen::VectorXd v = svd.matrixV().col(9);
  Eigen::Matrix3d quadric;
  quadric << v(0), v(3), v(4), v(3), v(1), v(5), v(4), v(5), v(2);
  const Eigen::Vector3d linear(v(6), v(7), v(8));
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(quadric);
  if (!lu.isInvertible()) {
    throw std::runtime_error("CalibrateMagnetometer: the samples do not define an ellipsoid");
  }
  const Eigen::Vector3d centre_scaled = -lu.solve(linear);
  const double k = centre_scaled.dot(quadric * centre_scaled) - v(9);
  const Eigen::Matrix3d shape = quadric / k;  // (y - c)^T shape (y - c) = 1
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(shape);
  if (!(eigen.eigenvalues()(0) > 0.0)) {
    throw std::runtime_error(
        "CalibrateMagnetometer: the fitted quadric is not an ellipsoid (samples too noisy or too "
        "few directions)");
  }
  const Eigen::Matrix3d sqrt_shape = eigen.eigenvectors() *
                                     eigen.eigenvalues().cwiseSqrt().asDiagonal() *
                                     eigen.eigenvectors().transpose();
  Eigen::Vector3d offset = centroid + scale * centre_scaled;
  Eigen::Matrix3d soft_iron = (field_strength_gauss / scale) * sqrt_shape;

  MagCalibration result;
  result.field_strength_gauss = field_strength_gauss;
  result.sample_count = n;
  if (options.refine) {
    // Gauss-Newton on r = |A (m - o)| - F over o (3) and the symmetric A (6).
    Eigen::Matrix<double, 6, 1> a = ParametersFromSymmetric(soft_iron);
    double previous_cost = std::numeric_limits<double>::infinity();
    for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
      const Eigen::Matrix3d a_matrix = SymmetricFromParameters(a);
      Eigen::Matrix<double, 9, 9> normal = Eigen::Matrix<double, 9, 9>::Zero();
      Eigen::Matrix<double, 9, 1> gradient = Eigen::Matrix<double, 9, 1>::Zero();
      double cost = 0.0;
      for (const Eigen::Vector3d& m : raw_in_imu_gauss) {
        const Eigen::Vector3d d = m - offset;
        const Eigen::Vector3d u = a_matrix * d;
        const double norm = u.norm();
        if (!(norm > 0.0)) continue;
        const double r = norm - field_strength_gauss;
        const Eigen::Vector3d unit = u / norm;
        Eigen::Matrix<double, 1, 9> j;
        j.head<3>() = -(unit.transpose() * a_matrix);
        j(3) = unit(0) * d(0);
        j(4) = unit(1) * d(1);
        j(5) = unit(2) * d(2);
        j(6) = unit(0) * d(1) + unit(1) * d(0);
        j(7) = unit(0) * d(2) + unit(2) * d(0);
        j(8) = unit(1) * d(2) + unit(2) * d(1);
        normal += j.transpose() * j;
        gradient += j.transpose() * r;
        cost += r * r;
      }
      const Eigen::Matrix<double, 9, 1> step = normal.ldlt().solve(-gradient);
      if (!step.allFinite()) break;
      offset += step.head<3>();
      a += step.tail<6>();
      if (std::abs(previous_cost - cost) <= 1e-15 * (1.0 + cost) ||
          step.norm() < 1e-13 * field_strength_gauss) {
        break;
      }
      previous_cost = cost;
    }
    soft_iron = SymmetricFromParameters(a);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> gains(soft_iron);
  const double smallest_gain = gains.eigenvalues()(0);
  const double largest_gain = gains.eigenvalues()(2);
  if (!(smallest_gain > 0.0) || largest_gain / smallest_gain > options.max_axis_ratio) {
    throw std::runtime_error("CalibrateMagnetometer: soft-iron axis ratio " +
                             std::to_string(largest_gain / smallest_gain) + " exceeds " +
                             std::to_string(options.max_axis_ratio));
  }
  std::vector<Eigen::Vector3d> calibrated;
  calibrated.reserve(raw_in_imu_gauss.size());
  for (const Eigen::Vector3d& m : raw_in_imu_gauss) calibrated.push_back(soft_iron * (m - offset));
  result.coverage = DirectionCoverage(calibrated);
  if (result.coverage < options.min_coverage) {
    throw std::runtime_error(
        "CalibrateMagnetometer: direction coverage " + std::to_string(result.coverage) + " below " +
        std::to_string(options.min_coverage) + " (rotate the box through all orientations)");
  }
  result.offset_in_imu_gauss = offset;
  result.soft_iron = soft_iron;
  result.rms_residual_gauss =
      RmsResidual(raw_in_imu_gauss, offset, soft_iron, field_strength_gauss);
  return result;
}

MagCalibration CalibrateMagnetometer(const std::vector<MagSample>& samples,
                                     double field_strength_gauss,
                                     const MagCalibrationOptions& options) {
  std::vector<Eigen::Vector3d> raw;
  raw.reserve(samples.size());
  for (const MagSample& sample : samples) {
    if (sample.instance == options.mag_instance) raw.push_back(sample.mag_in_imu_gauss);
  }
  return CalibrateMagnetometer(raw, field_strength_gauss, options);
}

Eigen::Vector3d ApplyMagCalibration(const MagCalibration& calibration,
                                    const Eigen::Vector3d& raw_in_imu_gauss) {
  return calibration.soft_iron * (raw_in_imu_gauss - calibration.offset_in_imu_gauss);
}

}  // namespace boresight
