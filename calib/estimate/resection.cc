#include "calib/estimate/resection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <ceres/ceres.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "calib/cost/resection_cost.h"
#include "calib/estimate/robust_loss.h"

namespace boresight {
namespace {

struct Candidate {
  const ImageObservation* observation = nullptr;
  const ControlPoint* point = nullptr;
  Eigen::Matrix2d sqrt_information = Eigen::Matrix2d::Identity();
  bool used = true;
  std::string reason;
  double test_statistic = 0.0;
};

std::optional<Eigen::Vector2d> Project(const Rigid3d& world_from_cam,
                                       const std::array<double, kNumIntrinsics>& intrinsics,
                                       const Eigen::Vector3d& point_in_world_m) {
  const Eigen::Vector3d point_in_cam = world_from_cam.Inverse() * point_in_world_m;
  Eigen::Vector2d pixel_px;
  if (!ProjectPointInCam(intrinsics.data(), point_in_cam.data(), pixel_px.data())) {
    return std::nullopt;
  }
  return pixel_px;
}

// Observation covariance sigma_px^2 I + J_X Sigma_X J_X^T, returned as its inverse square root.
Eigen::Matrix2d SqrtInformation(const Candidate& candidate, const Rigid3d& world_from_cam,
                                const std::array<double, kNumIntrinsics>& intrinsics,
                                const ResectionOptions& options) {
  const double sigma_px =
      candidate.observation->has_sigma ? candidate.observation->sigma_px : options.default_sigma_px;
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity() * sigma_px * sigma_px;
  const ControlPoint& point = *candidate.point;
  if (options.use_control_point_sigma && point.has_sigma) {
    Eigen::Matrix<double, 2, 3> jacobian;
    const double step_m = 1e-4;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d step = Eigen::Vector3d::Unit(i) * step_m;
      const auto plus = Project(world_from_cam, intrinsics, point.point_in_world_m + step);
      const auto minus = Project(world_from_cam, intrinsics, point.point_in_world_m - step);
      if (!plus || !minus) return Eigen::Matrix2d::Identity() / sigma_px;
      jacobian.col(i) = (*plus - *minus) / (2.0 * step_m);
    }
    const Eigen::Matrix3d point_covariance = point.sigma_in_world_m.cwiseAbs2().asDiagonal();
    covariance += jacobian * point_covariance * jacobian.transpose();
  }
  // W with W^T W = covariance^-1: W = L^-1 for covariance = L L^T.
  const Eigen::Matrix2d lower = covariance.llt().matrixL();
  return lower.inverse();
}

// Ratio of the 2nd to the 1st singular value of the centred points: 0 for collinear points.
double SpreadRatio(const std::vector<Candidate>& candidates) {
  Eigen::MatrixXd points(static_cast<Eigen::Index>(candidates.size()), 3);
  for (size_t i = 0; i < candidates.size(); ++i) {
    points.row(static_cast<Eigen::Index>(i)) = candidates[i].point->point_in_world_m.transpose();
  }
  const Eigen::RowVector3d mean = points.colwise().mean();
  points.rowwise() -= mean;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(points);
  const Eigen::Vector3d singular = svd.singularValues();
  if (singular[0] <= 0.0) return 0.0;
  return singular[1] / singular[0];
}

std::optional<Rigid3d> InitialPoseByPnp(const std::vector<Candidate>& candidates,
                                        const CameraIntrinsics& camera,
                                        const ResectionOptions& options) {
  std::vector<cv::Point3d> object_points;
  std::vector<cv::Point2d> image_points;
  for (const Candidate& c : candidates) {
    const Eigen::Vector3d& x = c.point->point_in_world_m;
    object_points.emplace_back(x.x(), x.y(), x.z());
    image_points.emplace_back(c.observation->pixel_px.x(), c.observation->pixel_px.y());
  }
  // Centre the points: PnP is better conditioned near the origin (UTM coordinates are large).
  cv::Point3d centre(0, 0, 0);
  for (const auto& p : object_points) centre += p;
  centre *= 1.0 / static_cast<double>(object_points.size());
  for (auto& p : object_points) p -= centre;

  const cv::Matx33d camera_matrix(camera.fx_px, 0, camera.cx_px, 0, camera.fy_px, camera.cy_px, 0,
                                  0, 1);
  const std::vector<double> distortion = {camera.k1, camera.k2, camera.p1, camera.p2, camera.k3};
  cv::Mat rvec;
  cv::Mat tvec;
  std::vector<int> inliers;
  bool ok = false;
  try {
    ok = cv::solvePnPRansac(object_points, image_points, camera_matrix, distortion, rvec, tvec,
                            false, options.ransac_max_iterations,
                            static_cast<float>(options.ransac_threshold_px),
                            options.ransac_confidence, inliers, cv::SOLVEPNP_ITERATIVE);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok || static_cast<int>(inliers.size()) < 4) return std::nullopt;
  const Eigen::Vector3d rotation_vector(rvec.at<double>(0), rvec.at<double>(1), rvec.at<double>(2));
  const Eigen::Vector3d translation(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  // cam_from_centred = (R, t); cam_from_world = cam_from_centred * centred_from_world.
  const Rigid3d cam_from_centred(QuaternionFromRotationVector(rotation_vector), translation);
  const Rigid3d centred_from_world(Eigen::Quaterniond::Identity(),
                                   -Eigen::Vector3d(centre.x, centre.y, centre.z));
  return (cam_from_centred * centred_from_world).Inverse();
}

struct SolveOutcome {
  bool converged = false;
  std::string message;
};

SolveOutcome Refine(std::vector<Candidate>& candidates, const std::array<double, kNumIntrinsics>& k,
                    const ResectionOptions& options, bool robust, Rigid3d* world_from_cam) {
  double rotation[4] = {world_from_cam->rotation.x(), world_from_cam->rotation.y(),
                        world_from_cam->rotation.z(), world_from_cam->rotation.w()};
  double position[3] = {world_from_cam->translation.x(), world_from_cam->translation.y(),
                        world_from_cam->translation.z()};
  ceres::Problem problem;
  for (const Candidate& c : candidates) {
    if (!c.used) continue;
    ceres::LossFunction* loss =
        robust ? MakeRobustLoss(options.robust_loss, options.robust_loss_scale_sigma) : nullptr;
    problem.AddResidualBlock(
        ResectionCost::Create(c.observation->pixel_px, c.point->point_in_world_m, k,
                              c.sqrt_information),
        loss, rotation, position);
  }
  problem.SetManifold(rotation, new ceres::EigenQuaternionManifold);
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = options.max_solver_iterations;
  solver_options.function_tolerance = 1e-13;
  solver_options.gradient_tolerance = 1e-13;
  solver_options.parameter_tolerance = 1e-13;
  solver_options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);
  *world_from_cam = Rigid3d(Eigen::Quaterniond(rotation[3], rotation[0], rotation[1], rotation[2]),
                            Eigen::Vector3d(position[0], position[1], position[2]));
  SolveOutcome outcome;
  // Ceres may end on "invalid steps" at an optimum it cannot improve in floating point: accept
  // that when the gradient there vanishes.
  const bool stationary = summary.IsSolutionUsable() && !summary.iterations.empty() &&
                          summary.iterations.back().gradient_max_norm < 1e-6;
  outcome.converged = summary.termination_type == ceres::CONVERGENCE || stationary;
  if (!outcome.converged) outcome.message = summary.message;
  return outcome;
}

// Whitened residuals and their Jacobian with respect to [world rotation vector, position].
void Linearise(const std::vector<Candidate>& candidates,
               const std::array<double, kNumIntrinsics>& k, const Rigid3d& world_from_cam,
               Eigen::VectorXd* residuals, Eigen::MatrixXd* jacobian) {
  double rotation[4] = {world_from_cam.rotation.x(), world_from_cam.rotation.y(),
                        world_from_cam.rotation.z(), world_from_cam.rotation.w()};
  double position[3] = {world_from_cam.translation.x(), world_from_cam.translation.y(),
                        world_from_cam.translation.z()};
  int rows = 0;
  for (const Candidate& c : candidates) rows += c.used ? 2 : 0;
  residuals->resize(rows);
  jacobian->resize(rows, 6);
  int row = 0;
  for (const Candidate& c : candidates) {
    if (!c.used) continue;
    std::unique_ptr<ceres::CostFunction> cost(ResectionCost::Create(
        c.observation->pixel_px, c.point->point_in_world_m, k, c.sqrt_information));
    double r[2];
    double d_rotation[2 * 4];
    double d_position[2 * 3];
    const double* parameters[2] = {rotation, position};
    double* jacobians[2] = {d_rotation, d_position};
    cost->Evaluate(parameters, r, jacobians);
    // Quaternion (x, y, z, w) derivative of a left perturbation Exp(theta) * q at theta = 0:
    // dq/dtheta = 0.5 * [q]_L restricted to the vector part (Hamilton, Eigen order).
    const Eigen::Quaterniond& q = world_from_cam.rotation;
    Eigen::Matrix<double, 4, 3> dq_dtheta;
    // Exp(theta) * q ~ (1, theta/2) * q; the product (0, v) * q has components
    // x = v.x q.w + v.y q.z - v.z q.y, y = -v.x q.z + v.y q.w + v.z q.x,
    // z = v.x q.y - v.y q.x + v.z q.w, w = -v.x q.x - v.y q.y - v.z q.z.
    dq_dtheta << q.w(), q.z(), -q.y(),  //
        -q.z(), q.w(), q.x(),           //
        q.y(), -q.x(), q.w(),           //
        -q.x(), -q.y(), -q.z();
    dq_dtheta *= 0.5;
    const Eigen::Map<const Eigen::Matrix<double, 2, 4, Eigen::RowMajor>> j_q(d_rotation);
    const Eigen::Map<const Eigen::Matrix<double, 2, 3, Eigen::RowMajor>> j_c(d_position);
    residuals->segment<2>(row) = Eigen::Vector2d(r[0], r[1]);
    jacobian->block<2, 3>(row, 0) = j_q * dq_dtheta;
    jacobian->block<2, 3>(row, 3) = j_c;
    row += 2;
  }
}

}  // namespace

void ResectionOptions::Check() const {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("resection options: " + what);
  };
  if (min_points < 4) fail("min_points must be at least 4");
  if (!(default_sigma_px > 0.0)) fail("default_sigma_px must be positive");
  if (!(ransac_threshold_px > 0.0)) fail("ransac_threshold_px must be positive");
  if (!(ransac_confidence > 0.0 && ransac_confidence < 1.0)) {
    fail("ransac_confidence must be in (0, 1)");
  }
  if (ransac_max_iterations < 1) fail("ransac_max_iterations must be at least 1");
  CheckRobustLossName(robust_loss, "resection options: robust_loss");
  if (!(robust_loss_scale_sigma > 0.0)) fail("robust_loss_scale_sigma must be positive");
  if (!(outlier_alpha > 0.0 && outlier_alpha < 0.5)) fail("outlier_alpha must be in (0, 0.5)");
  if (!(min_spread_ratio >= 0.0 && min_spread_ratio < 1.0)) {
    fail("min_spread_ratio must be in [0, 1)");
  }
  if (max_solver_iterations < 1) fail("max_solver_iterations must be at least 1");
}

const char* SolveStatusName(SolveStatus status) {
  switch (status) {
    case SolveStatus::kOk:
      return "ok";
    case SolveStatus::kTooFewPoints:
      return "too_few_points";
    case SolveStatus::kDegenerate:
      return "degenerate";
    case SolveStatus::kPnpFailed:
      return "pnp_failed";
    case SolveStatus::kNotConverged:
      return "not_converged";
  }
  return "unknown";
}

ResectionResult ResectImage(const std::string& image_name,
                            const std::vector<ImageObservation>& observations,
                            const std::map<std::string, ControlPoint>& control_points,
                            const CameraIntrinsics& camera, const ResectionOptions& options) {
  options.Check();
  ResectionResult result;
  result.image_name = image_name;
  const std::array<double, kNumIntrinsics> k = camera.ToParams();

  std::vector<Candidate> candidates;
  for (const ImageObservation& observation : observations) {
    if (observation.image_name != image_name) {
      throw std::invalid_argument("ResectImage(" + image_name + "): got an observation of image " +
                                  observation.image_name);
    }
    const auto it = control_points.find(observation.point_id);
    if (it == control_points.end()) {
      ++result.num_unknown_points;
      continue;
    }
    Candidate candidate;
    candidate.observation = &observation;
    candidate.point = &it->second;
    candidates.push_back(candidate);
  }
  result.num_observations = static_cast<int>(candidates.size());

  const auto finish = [&](SolveStatus status, const std::string& message) {
    result.status = status;
    result.message = message;
    result.residuals.clear();
    for (const Candidate& c : candidates) {
      ObservationResidual r;
      r.image_name = image_name;
      r.point_id = c.observation->point_id;
      r.source_line = c.observation->source_line;
      r.observed_px = c.observation->pixel_px;
      r.test_statistic = c.test_statistic;
      r.rejected = !c.used;
      r.reason = c.reason;
      if (status != SolveStatus::kOk && c.used) {
        r.reason = std::string("image not oriented: ") + SolveStatusName(status);
      }
      if (status == SolveStatus::kOk) {
        const auto projected = Project(result.world_from_cam, k, c.point->point_in_world_m);
        r.residual_px = projected ? Eigen::Vector2d(c.observation->pixel_px - *projected)
                                  : Eigen::Vector2d::Constant(std::nan(""));
      } else {
        r.residual_px = Eigen::Vector2d::Constant(std::nan(""));
      }
      result.residuals.push_back(r);
    }
    // A failed image used nothing; its rejections (if any came before the failure) stay counted.
    const int not_rejected = static_cast<int>(
        std::count_if(candidates.begin(), candidates.end(), [](const auto& c) { return c.used; }));
    result.num_rejected = result.num_observations - not_rejected;
    result.num_used = status == SolveStatus::kOk ? not_rejected : 0;
    return result;
  };

  if (result.num_observations < options.min_points) {
    std::ostringstream message;
    message << result.num_observations << " observations of control points, at least "
            << options.min_points << " needed";
    return finish(SolveStatus::kTooFewPoints, message.str());
  }
  if (SpreadRatio(candidates) < options.min_spread_ratio) {
    return finish(SolveStatus::kDegenerate, "the observed control points are (nearly) collinear");
  }
  const std::optional<Rigid3d> initial = InitialPoseByPnp(candidates, camera, options);
  if (!initial) return finish(SolveStatus::kPnpFailed, "PnP (RANSAC) found no pose");
  result.world_from_cam = *initial;

  for (Candidate& c : candidates) {
    c.sqrt_information = SqrtInformation(c, result.world_from_cam, k, options);
  }
  SolveOutcome outcome = Refine(candidates, k, options, true, &result.world_from_cam);

  const int max_rejections =
      options.max_rejections >= 0 ? options.max_rejections : result.num_observations / 2;
  const double threshold = std::sqrt(-2.0 * std::log(options.outlier_alpha));
  int rejections = 0;
  Eigen::VectorXd residuals;
  Eigen::MatrixXd jacobian;
  Matrix6d normal_inverse = Matrix6d::Zero();
  while (true) {
    for (Candidate& c : candidates) {
      if (c.used) c.sqrt_information = SqrtInformation(c, result.world_from_cam, k, options);
    }
    outcome = Refine(candidates, k, options, false, &result.world_from_cam);
    Linearise(candidates, k, result.world_from_cam, &residuals, &jacobian);
    const Matrix6d normal = jacobian.transpose() * jacobian;
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(normal);
    const double min_eigen = eigen.eigenvalues()(0);
    const double max_eigen = eigen.eigenvalues()(5);
    if (!(min_eigen > 1e-12 * max_eigen)) {
      return finish(SolveStatus::kDegenerate, "the pose is not determined by these points");
    }
    normal_inverse = normal.inverse();
    const Eigen::MatrixXd q_vv = Eigen::MatrixXd::Identity(residuals.size(), residuals.size()) -
                                 jacobian * normal_inverse * jacobian.transpose();
    Candidate* worst = nullptr;
    double worst_statistic = 0.0;
    int row = 0;
    for (Candidate& c : candidates) {
      if (!c.used) continue;
      const Eigen::Matrix2d block = q_vv.block<2, 2>(row, row);
      const Eigen::Vector2d v = residuals.segment<2>(row);
      row += 2;
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> block_eigen(block);
      // An observation with (almost) no redundancy cannot be tested.
      c.test_statistic =
          block_eigen.eigenvalues()(0) > 1e-6 ? std::sqrt(v.dot(block.inverse() * v)) : 0.0;
      if (c.test_statistic > worst_statistic) {
        worst_statistic = c.test_statistic;
        worst = &c;
      }
    }
    if (worst == nullptr || worst_statistic <= threshold || rejections >= max_rejections) break;
    const int used = static_cast<int>(
        std::count_if(candidates.begin(), candidates.end(), [](const auto& c) { return c.used; }));
    if (used - 1 < options.min_points) break;
    worst->used = false;
    std::ostringstream reason;
    reason.precision(3);
    reason << "normalised residual " << worst_statistic << " > " << threshold
           << " (alpha = " << options.outlier_alpha << ")";
    worst->reason = reason.str();
    ++rejections;
  }
  if (!outcome.converged) {
    return finish(SolveStatus::kNotConverged, "refinement did not converge: " + outcome.message);
  }
  result.covariance = normal_inverse;
  result.redundancy = static_cast<int>(residuals.size()) - 6;
  result.sigma0 = result.redundancy > 0 ? std::sqrt(residuals.squaredNorm() / result.redundancy)
                                        : std::numeric_limits<double>::quiet_NaN();
  finish(SolveStatus::kOk, "");
  double sum_squares = 0.0;
  int count = 0;
  for (const ObservationResidual& r : result.residuals) {
    if (r.rejected) continue;
    sum_squares += r.residual_px.squaredNorm();
    count += 2;
  }
  result.rms_reprojection_px = count > 0 ? std::sqrt(sum_squares / count) : 0.0;
  return result;
}

}  // namespace boresight
