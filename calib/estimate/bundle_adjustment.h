// Bundle adjustment of all images of a campaign in the control frame.
//
// Unknowns: world_from_cam of every image (quaternion + cam_in_world_m), the world coordinates of
// every observed point, and the camera's intrinsics (one camera; selected terms only).
// Observations: image points (sigma_px each), and surveyed control points as weighted
// observations of their own coordinates (sigma_in_world_m per axis).
// Control points are, each: `fixed` (coordinates constant), `weighted` (surveyed value with its
// sigma) or `free` (a check point: estimated from the images only, then compared with the survey).
// Tie points (observed ids that are no control point) are always free.
// Gross errors: rounds of robust solves, rejecting observations whose standardised residual
// |v| / sigma_px exceeds the threshold; a final plain least-squares solve gives the covariance.
// Covariances are at the a-priori scale (sigma0 = 1); the a-posteriori sigma0 is reported.
// Frames: world (metres), cam (OpenCV). Pose covariance convention: pose_covariance.h.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "calib/camera/camera.h"
#include "calib/cost/reprojection_cost.h"
#include "calib/estimate/control_point.h"
#include "calib/estimate/observation_residual.h"
#include "calib/estimate/pose_covariance.h"
#include "calib/geometry/rigid3.h"

namespace boresight {

// Names of the self-calibration terms, in BundleCameraIndex order.
inline constexpr std::array<const char*, kBundleCameraSize> kBundleCameraTermNames = {
    "f", "aspect", "cx", "cy", "k1", "k2", "p1", "p2", "k3"};

struct BundleAdjustmentOptions {
  std::vector<std::string> self_calibrate;       // terms of kBundleCameraTermNames to estimate
  std::string control_point_mode = "weighted";   // weighted, fixed or free: all control points
  std::vector<std::string> fixed_points;         // ids held fixed whatever the mode
  std::vector<std::string> free_points;          // ids used as check points whatever the mode
  double default_control_point_sigma_m = 0.005;  // for weighted points without sigma columns
  double default_sigma_px = 1.0;                 // for observations without their own sigma
  std::string robust_loss = "huber";             // none, huber or cauchy (rejection rounds)
  double robust_loss_scale_sigma = 2.0;          // robust loss knee, in sigmas
  double outlier_threshold_sigma = 4.0;          // reject when |v| / sigma_px is above this
  int max_outlier_rounds = 3;                    // robust solve + rejection rounds
  int max_iterations = 200;                      // Ceres iterations per solve
  int num_threads = 1;                           // Ceres threads
  bool compute_covariance = true;                // poses, points and intrinsics

  // Throws std::invalid_argument naming the first invalid field.
  void Check() const;
};

struct BundleImage {
  std::string name;
  Rigid3d world_from_cam;  // initial value (from resection)
};

struct BundleAdjustmentInput {
  CameraIntrinsics camera;  // initial intrinsics
  std::vector<BundleImage> images;
  std::map<std::string, ControlPoint> control_points;
  std::vector<ImageObservation> observations;  // of control points and tie points
  // Initial world coordinates of tie points; those missing are triangulated from the images.
  std::map<std::string, Eigen::Vector3d> tie_points_in_world_m;
};

struct BundleImageResult {
  std::string name;
  Rigid3d world_from_cam;
  Matrix6d covariance = Matrix6d::Zero();  // pose_covariance.h convention, a-priori scale
  int num_used = 0;
  int num_rejected = 0;
  double rms_reprojection_px = 0.0;
};

struct BundlePointResult {
  std::string id;
  std::string role;  // fixed, weighted, free (check point) or tie
  Eigen::Vector3d point_in_world_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_in_world_m = Eigen::Vector3d::Zero();  // zero for fixed points
  // adjusted - surveyed, for control points (zero for tie points).
  Eigen::Vector3d adjusted_minus_surveyed_m = Eigen::Vector3d::Zero();
  int num_observations = 0;  // used image observations
};

struct BundleAdjustmentResult {
  bool success = false;
  std::string message;  // why it failed, or the solver's report
  CameraIntrinsics camera;
  std::array<double, kBundleCameraSize> camera_block{};        // adjusted, BundleCameraIndex order
  std::array<double, kBundleCameraSize> camera_block_sigma{};  // 0 for terms held fixed
  std::array<bool, kBundleCameraSize> camera_block_estimated{};
  Eigen::Matrix<double, kBundleCameraSize, kBundleCameraSize> camera_correlation =
      Eigen::Matrix<double, kBundleCameraSize, kBundleCameraSize>::Identity();
  std::vector<BundleImageResult> images;
  std::vector<BundlePointResult> points;
  std::vector<ObservationResidual> residuals;
  int num_rejected = 0;
  int num_residuals = 0;
  int num_parameters = 0;
  int redundancy = 0;
  double sigma0 = 0.0;  // a-posteriori standard deviation of unit weight
  int num_iterations = 0;
  double final_cost = 0.0;
};

// Runs the adjustment. Never throws for a bad configuration of the data (too few control points,
// failed solve): `success` and `message` say what went wrong. Throws std::invalid_argument for
// invalid options (unknown self-calibration term, ...).
BundleAdjustmentResult RunBundleAdjustment(const BundleAdjustmentInput& input,
                                           const BundleAdjustmentOptions& options);

}  // namespace boresight
