#include "calib/estimate/bundle_adjustment.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>

#include <ceres/ceres.h>

#include "calib/cost/bundle_cost.h"
#include "calib/estimate/robust_loss.h"

namespace boresight {
namespace {

struct PoseBlock {
  std::array<double, 4> rotation;  // world_from_cam, Eigen order x, y, z, w
  std::array<double, 3> position;  // cam_in_world_m
};

struct PointBlock {
  std::string id;
  std::string role;
  std::array<double, 3> position;
  const ControlPoint* control = nullptr;
};

struct ObservationRef {
  const ImageObservation* observation = nullptr;
  int image_index = 0;
  int point_index = 0;
  bool used = true;
  std::string reason;
  double statistic = 0.0;
};

int TermIndex(const std::string& name) {
  for (int i = 0; i < kBundleCameraSize; ++i) {
    if (name == kBundleCameraTermNames[i]) return i;
  }
  return -1;
}

// Linear least-squares intersection of the rays towards a tie point (distortion ignored: it is
// only the initial value).
bool TriangulateTiePoint(const std::vector<const ImageObservation*>& observations,
                         const std::map<std::string, int>& image_index,
                         const std::vector<PoseBlock>& poses, const CameraIntrinsics& camera,
                         Eigen::Vector3d* point_in_world_m) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  int rays = 0;
  for (const ImageObservation* o : observations) {
    const auto it = image_index.find(o->image_name);
    if (it == image_index.end()) continue;
    const PoseBlock& pose = poses[static_cast<size_t>(it->second)];
    const Eigen::Quaterniond world_from_cam(pose.rotation[3], pose.rotation[0], pose.rotation[1],
                                            pose.rotation[2]);
    const Eigen::Vector3d ray_in_cam((o->pixel_px.x() - camera.cx_px) / camera.fx_px,
                                     (o->pixel_px.y() - camera.cy_px) / camera.fy_px, 1.0);
    const Eigen::Vector3d direction = (world_from_cam * ray_in_cam).normalized();
    const Eigen::Vector3d centre(pose.position[0], pose.position[1], pose.position[2]);
    const Eigen::Matrix3d projector =
        Eigen::Matrix3d::Identity() - direction * direction.transpose();
    normal += projector;
    rhs += projector * centre;
    ++rays;
  }
  if (rays < 2) return false;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(normal);
  if (eigen.eigenvalues()(0) < 1e-8 * eigen.eigenvalues()(2)) return false;
  *point_in_world_m = normal.ldlt().solve(rhs);
  return true;
}

}  // namespace

void BundleAdjustmentOptions::Check() const {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("bundle adjustment options: " + what);
  };
  for (const std::string& term : self_calibrate) {
    if (TermIndex(term) < 0) {
      fail("self_calibrate: '" + term + "' is not one of f, aspect, cx, cy, k1, k2, p1, p2, k3");
    }
  }
  if (control_point_mode != "weighted" && control_point_mode != "fixed" &&
      control_point_mode != "free") {
    fail("control_point_mode: '" + control_point_mode + "' is not one of weighted, fixed, free");
  }
  if (!(default_control_point_sigma_m > 0.0)) fail("default_control_point_sigma_m must be > 0");
  if (!(default_sigma_px > 0.0)) fail("default_sigma_px must be positive");
  CheckRobustLossName(robust_loss, "bundle adjustment options: robust_loss");
  if (!(robust_loss_scale_sigma > 0.0)) fail("robust_loss_scale_sigma must be positive");
  if (!(outlier_threshold_sigma > 0.0)) fail("outlier_threshold_sigma must be positive");
  if (max_outlier_rounds < 0) fail("max_outlier_rounds must not be negative");
  if (max_iterations < 1) fail("max_iterations must be at least 1");
  if (num_threads < 1) fail("num_threads must be at least 1");
}

BundleAdjustmentResult RunBundleAdjustment(const BundleAdjustmentInput& input,
                                           const BundleAdjustmentOptions& options) {
  options.Check();
  BundleAdjustmentResult result;
  const CameraIntrinsics& camera = input.camera;

  // Poses.
  std::vector<PoseBlock> poses;
  std::map<std::string, int> image_index;
  for (const BundleImage& image : input.images) {
    if (image_index.count(image.name) != 0) {
      throw std::invalid_argument("bundle adjustment: image " + image.name + " given twice");
    }
    image_index[image.name] = static_cast<int>(poses.size());
    const Eigen::Quaterniond q = image.world_from_cam.rotation.normalized();
    const Eigen::Vector3d& c = image.world_from_cam.translation;
    poses.push_back({{q.x(), q.y(), q.z(), q.w()}, {c.x(), c.y(), c.z()}});
  }

  // Points: control points by role, tie points triangulated.
  const std::set<std::string> fixed_ids(options.fixed_points.begin(), options.fixed_points.end());
  const std::set<std::string> free_ids(options.free_points.begin(), options.free_points.end());
  std::vector<PointBlock> points;
  std::map<std::string, int> point_index;
  std::map<std::string, std::vector<const ImageObservation*>> tie_observations;
  for (const ImageObservation& o : input.observations) {
    if (image_index.count(o.image_name) == 0) continue;
    if (input.control_points.count(o.point_id) == 0) tie_observations[o.point_id].push_back(&o);
  }
  int datum_points = 0;
  for (const auto& [id, control] : input.control_points) {
    std::string role = options.control_point_mode;
    if (fixed_ids.count(id) != 0) role = "fixed";
    if (free_ids.count(id) != 0) role = "free";
    if (role != "free") ++datum_points;
    point_index[id] = static_cast<int>(points.size());
    const Eigen::Vector3d& x = control.point_in_world_m;
    points.push_back({id, role, {x.x(), x.y(), x.z()}, &control});
  }
  int untriangulated = 0;
  for (const auto& [id, observations] : tie_observations) {
    Eigen::Vector3d x;
    const auto given = input.tie_points_in_world_m.find(id);
    if (given != input.tie_points_in_world_m.end()) {
      x = given->second;
    } else if (!TriangulateTiePoint(observations, image_index, poses, camera, &x)) {
      ++untriangulated;
      continue;
    }
    point_index[id] = static_cast<int>(points.size());
    points.push_back({id, "tie", {x.x(), x.y(), x.z()}, nullptr});
  }
  if (datum_points < 3) {
    result.message =
        "the datum is undefined: at least 3 fixed or weighted control points are "
        "needed, " +
        std::to_string(datum_points) + " given";
    return result;
  }

  // Observations.
  std::vector<ObservationRef> refs;
  for (const ImageObservation& o : input.observations) {
    const auto image = image_index.find(o.image_name);
    const auto point = point_index.find(o.point_id);
    if (image == image_index.end() || point == point_index.end()) continue;
    ObservationRef ref;
    ref.observation = &o;
    ref.image_index = image->second;
    ref.point_index = point->second;
    refs.push_back(ref);
  }

  // Camera block.
  std::array<double, kBundleCameraSize> camera_block = {camera.fx_px, camera.fy_px / camera.fx_px,
                                                        camera.cx_px, camera.cy_px,
                                                        camera.k1,    camera.k2,
                                                        camera.p1,    camera.p2,
                                                        camera.k3};
  std::array<bool, kBundleCameraSize> estimated{};
  for (const std::string& term : options.self_calibrate) estimated[TermIndex(term)] = true;
  std::vector<int> constant_terms;
  for (int i = 0; i < kBundleCameraSize; ++i) {
    if (!estimated[i]) constant_terms.push_back(i);
  }
  const bool camera_free = static_cast<int>(constant_terms.size()) < kBundleCameraSize;

  const auto sigma_px_of = [&](const ImageObservation& o) {
    return o.has_sigma ? o.sigma_px : options.default_sigma_px;
  };
  const auto point_sigma_of = [&](const PointBlock& p) -> Eigen::Vector3d {
    if (p.control != nullptr && p.control->has_sigma) return p.control->sigma_in_world_m;
    return Eigen::Vector3d::Constant(options.default_control_point_sigma_m);
  };

  ceres::Solver::Summary summary;
  std::unique_ptr<ceres::Problem> problem;
  const auto build_and_solve = [&](bool robust) {
    ceres::Problem::Options problem_options;
    problem_options.manifold_ownership = ceres::TAKE_OWNERSHIP;
    problem = std::make_unique<ceres::Problem>(problem_options);
    for (const ObservationRef& ref : refs) {
      if (!ref.used) continue;
      PoseBlock& pose = poses[static_cast<size_t>(ref.image_index)];
      PointBlock& point = points[static_cast<size_t>(ref.point_index)];
      problem->AddResidualBlock(
          BundleReprojectionCost::Create(ref.observation->pixel_px, sigma_px_of(*ref.observation)),
          robust ? MakeRobustLoss(options.robust_loss, options.robust_loss_scale_sigma) : nullptr,
          pose.rotation.data(), pose.position.data(), point.position.data(), camera_block.data());
    }
    for (PointBlock& point : points) {
      if (!problem->HasParameterBlock(point.position.data())) continue;
      if (point.role == "fixed") {
        problem->SetParameterBlockConstant(point.position.data());
      } else if (point.role == "weighted") {
        const Eigen::Vector3d& surveyed = point.control->point_in_world_m;
        problem->AddResidualBlock(PointPriorCost::Create(surveyed, point_sigma_of(point)), nullptr,
                                  point.position.data());
      }
    }
    for (PoseBlock& pose : poses) {
      if (problem->HasParameterBlock(pose.rotation.data())) {
        problem->SetManifold(pose.rotation.data(), new ceres::EigenQuaternionManifold);
      }
    }
    if (problem->HasParameterBlock(camera_block.data())) {
      if (!camera_free) {
        problem->SetParameterBlockConstant(camera_block.data());
      } else if (!constant_terms.empty()) {
        problem->SetManifold(camera_block.data(),
                             new ceres::SubsetManifold(kBundleCameraSize, constant_terms));
      }
    }
    ceres::Solver::Options solver_options;
    solver_options.linear_solver_type = ceres::SPARSE_SCHUR;
    solver_options.max_num_iterations = options.max_iterations;
    solver_options.num_threads = options.num_threads;
    solver_options.function_tolerance = 1e-12;
    solver_options.gradient_tolerance = 1e-12;
    solver_options.parameter_tolerance = 1e-12;
    ceres::Solve(solver_options, problem.get(), &summary);
    result.num_iterations += static_cast<int>(summary.iterations.size());
  };

  const auto standardised = [&](const ObservationRef& ref) -> std::pair<Eigen::Vector2d, double> {
    const PoseBlock& pose = poses[static_cast<size_t>(ref.image_index)];
    const PointBlock& point = points[static_cast<size_t>(ref.point_index)];
    double intrinsics[kNumIntrinsics];
    IntrinsicsFromBundleCamera(camera_block.data(), intrinsics);
    Eigen::Vector2d projected;
    if (!ProjectWorldPoint(pose.rotation.data(), pose.position.data(), point.position.data(),
                           intrinsics, projected.data())) {
      return {Eigen::Vector2d::Constant(std::nan("")), std::numeric_limits<double>::infinity()};
    }
    const Eigen::Vector2d residual_px = ref.observation->pixel_px - projected;
    return {residual_px, residual_px.norm() / sigma_px_of(*ref.observation)};
  };

  for (int round = 0; round < options.max_outlier_rounds; ++round) {
    build_and_solve(true);
    int rejected_now = 0;
    for (ObservationRef& ref : refs) {
      if (!ref.used) continue;
      const double statistic = standardised(ref).second;
      if (statistic > options.outlier_threshold_sigma) {
        ref.used = false;
        ref.statistic = statistic;
        std::ostringstream reason;
        reason.precision(3);
        reason << "standardised residual " << statistic << " > " << options.outlier_threshold_sigma
               << " (round " << round + 1 << ")";
        ref.reason = reason.str();
        ++rejected_now;
      }
    }
    if (rejected_now == 0) break;
  }
  build_and_solve(false);
  if (summary.termination_type != ceres::CONVERGENCE) {
    result.message = "the adjustment did not converge: " + summary.message;
    return result;
  }

  // Outcomes per observation, image and point.
  result.images.resize(poses.size());
  for (const auto& [name, index] : image_index) {
    BundleImageResult& image = result.images[static_cast<size_t>(index)];
    const PoseBlock& pose = poses[static_cast<size_t>(index)];
    image.name = name;
    image.world_from_cam = Rigid3d(
        Eigen::Quaterniond(pose.rotation[3], pose.rotation[0], pose.rotation[1], pose.rotation[2]),
        Eigen::Vector3d(pose.position[0], pose.position[1], pose.position[2]));
  }
  std::vector<double> image_sum_squares(poses.size(), 0.0);
  std::vector<int> point_observations(points.size(), 0);
  double sum_whitened_squares = 0.0;
  for (ObservationRef& ref : refs) {
    const auto [residual_px, statistic] = standardised(ref);
    ObservationResidual r;
    r.image_name = ref.observation->image_name;
    r.point_id = ref.observation->point_id;
    r.source_line = ref.observation->source_line;
    r.observed_px = ref.observation->pixel_px;
    r.residual_px = residual_px;
    r.test_statistic = ref.used ? statistic : ref.statistic;
    r.rejected = !ref.used;
    r.reason = ref.reason;
    result.residuals.push_back(r);
    BundleImageResult& image = result.images[static_cast<size_t>(ref.image_index)];
    if (ref.used) {
      ++image.num_used;
      image_sum_squares[static_cast<size_t>(ref.image_index)] += residual_px.squaredNorm();
      ++point_observations[static_cast<size_t>(ref.point_index)];
      sum_whitened_squares += statistic * statistic;
    } else {
      ++image.num_rejected;
      ++result.num_rejected;
    }
  }
  for (size_t i = 0; i < result.images.size(); ++i) {
    BundleImageResult& image = result.images[i];
    image.rms_reprojection_px =
        image.num_used > 0 ? std::sqrt(image_sum_squares[i] / (2.0 * image.num_used)) : 0.0;
  }
  double prior_squares = 0.0;
  for (const PointBlock& point : points) {
    if (point.role != "weighted" || !problem->HasParameterBlock(point.position.data())) continue;
    const Eigen::Vector3d difference =
        Eigen::Vector3d(point.position.data()) - point.control->point_in_world_m;
    prior_squares += difference.cwiseQuotient(point_sigma_of(point)).squaredNorm();
  }
  result.num_residuals = problem->NumResiduals();
  int tangent_parameters = 0;
  {
    std::vector<double*> blocks;
    problem->GetParameterBlocks(&blocks);
    for (double* block : blocks) {
      if (!problem->IsParameterBlockConstant(block)) {
        tangent_parameters += problem->ParameterBlockTangentSize(block);
      }
    }
  }
  result.num_parameters = tangent_parameters;
  result.redundancy = result.num_residuals - tangent_parameters;
  result.sigma0 = result.redundancy > 0
                      ? std::sqrt((sum_whitened_squares + prior_squares) / result.redundancy)
                      : std::numeric_limits<double>::quiet_NaN();
  result.final_cost = summary.final_cost;

  // Covariances.
  std::array<double, kBundleCameraSize> camera_sigma{};
  if (options.compute_covariance) {
    ceres::Covariance::Options covariance_options;
    covariance_options.num_threads = options.num_threads;
    covariance_options.apply_loss_function = false;
    ceres::Covariance covariance(covariance_options);
    std::vector<std::pair<const double*, const double*>> blocks;
    for (const PoseBlock& pose : poses) {
      if (!problem->HasParameterBlock(pose.rotation.data())) continue;
      blocks.emplace_back(pose.rotation.data(), pose.rotation.data());
      blocks.emplace_back(pose.rotation.data(), pose.position.data());
      blocks.emplace_back(pose.position.data(), pose.position.data());
    }
    for (const PointBlock& point : points) {
      if (point.role == "fixed" || !problem->HasParameterBlock(point.position.data())) continue;
      blocks.emplace_back(point.position.data(), point.position.data());
    }
    if (camera_free && problem->HasParameterBlock(camera_block.data())) {
      blocks.emplace_back(camera_block.data(), camera_block.data());
    }
    if (!covariance.Compute(blocks, problem.get())) {
      result.message =
          "the covariance could not be computed (rank-deficient problem: check the "
          "datum and the self-calibration terms)";
      return result;
    }
    for (size_t i = 0; i < poses.size(); ++i) {
      const PoseBlock& pose = poses[i];
      if (!problem->HasParameterBlock(pose.rotation.data())) continue;
      Eigen::Matrix<double, 3, 3, Eigen::RowMajor> rr;
      Eigen::Matrix<double, 3, 3, Eigen::RowMajor> rc;
      Eigen::Matrix<double, 3, 3, Eigen::RowMajor> cc;
      covariance.GetCovarianceBlockInTangentSpace(pose.rotation.data(), pose.rotation.data(),
                                                  rr.data());
      covariance.GetCovarianceBlockInTangentSpace(pose.rotation.data(), pose.position.data(),
                                                  rc.data());
      covariance.GetCovarianceBlock(pose.position.data(), pose.position.data(), cc.data());
      // Ceres' quaternion tangent is half the rotation vector (left perturbation).
      Matrix6d& c = result.images[i].covariance;
      c.block<3, 3>(0, 0) = 4.0 * rr;
      c.block<3, 3>(0, 3) = 2.0 * rc;
      c.block<3, 3>(3, 0) = 2.0 * rc.transpose();
      c.block<3, 3>(3, 3) = cc;
    }
    for (size_t i = 0; i < points.size(); ++i) {
      const PointBlock& point = points[i];
      if (point.role == "fixed" || !problem->HasParameterBlock(point.position.data())) continue;
      Eigen::Matrix<double, 3, 3, Eigen::RowMajor> pp;
      covariance.GetCovarianceBlock(point.position.data(), point.position.data(), pp.data());
      result.points.push_back({});
      result.points.back().sigma_in_world_m = pp.diagonal().cwiseMax(0.0).cwiseSqrt();
      result.points.back().id = point.id;
    }
    if (camera_free && problem->HasParameterBlock(camera_block.data())) {
      Eigen::Matrix<double, kBundleCameraSize, kBundleCameraSize, Eigen::RowMajor> cam;
      covariance.GetCovarianceBlock(camera_block.data(), camera_block.data(), cam.data());
      for (int i = 0; i < kBundleCameraSize; ++i) {
        camera_sigma[i] = estimated[i] ? std::sqrt(std::max(cam(i, i), 0.0)) : 0.0;
      }
      for (int i = 0; i < kBundleCameraSize; ++i) {
        for (int j = 0; j < kBundleCameraSize; ++j) {
          result.camera_correlation(i, j) = (estimated[i] && estimated[j])
                                                ? cam(i, j) / (camera_sigma[i] * camera_sigma[j])
                                                : (i == j ? 1.0 : 0.0);
        }
      }
    }
  }

  // Point results in a stable order: control points, then tie points, each by id.
  std::map<std::string, Eigen::Vector3d> point_sigma;
  for (const BundlePointResult& p : result.points) point_sigma[p.id] = p.sigma_in_world_m;
  result.points.clear();
  for (size_t i = 0; i < points.size(); ++i) {
    const PointBlock& point = points[i];
    BundlePointResult p;
    p.id = point.id;
    p.role = point.role;
    p.point_in_world_m = Eigen::Vector3d(point.position.data());
    const auto sigma = point_sigma.find(point.id);
    if (sigma != point_sigma.end()) p.sigma_in_world_m = sigma->second;
    if (point.control != nullptr) {
      p.adjusted_minus_surveyed_m = p.point_in_world_m - point.control->point_in_world_m;
    }
    p.num_observations = point_observations[i];
    result.points.push_back(p);
  }

  result.camera_block = camera_block;
  result.camera_block_sigma = camera_sigma;
  result.camera_block_estimated = estimated;
  double intrinsics[kNumIntrinsics];
  IntrinsicsFromBundleCamera(camera_block.data(), intrinsics);
  result.camera = CameraIntrinsics::FromParams(intrinsics, camera.width_px, camera.height_px);
  result.success = true;
  std::ostringstream message;
  message << summary.BriefReport();
  if (untriangulated > 0) {
    message << "; " << untriangulated << " tie point(s) seen in fewer than 2 solved images skipped";
  }
  result.message = message.str();
  return result;
}

}  // namespace boresight
