// Single-image resection: the pose world_from_cam of one photo from image observations of
// surveyed control points, with its covariance and gross-error detection.
//
// Steps: (1) PnP in RANSAC (OpenCV) for a first pose; (2) Ceres refinement with a robust loss;
// (3) data snooping: plain least squares, the normalised residual of every observation
//     w_i = sqrt(v_i^T (Q_vv)_ii^-1 v_i)   (v_i whitened, 2 degrees of freedom, a-priori sigma0 =
//     1) is tested against sqrt(chi2_2(1 - alpha)) = sqrt(-2 ln alpha); the worst observation above
//     it is rejected and the adjustment repeated, one observation at a time.
// Each observation's covariance is sigma_px^2 I plus the control point's surveyed covariance
// propagated into the image, so points with large survey sigma weigh less.
// Frames: world (control points, metres), cam (OpenCV). Pose covariance: pose_covariance.h.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "calib/camera/camera.h"
#include "calib/estimate/control_point.h"
#include "calib/estimate/observation_residual.h"
#include "calib/estimate/pose_covariance.h"
#include "calib/geometry/rigid3.h"

namespace boresight {

struct ResectionOptions {
  int min_points = 6;                    // fewer usable points: the image fails
  double default_sigma_px = 1.0;         // for observations without their own sigma
  double ransac_threshold_px = 8.0;      // PnP RANSAC inlier threshold
  double ransac_confidence = 0.9999;     // PnP RANSAC confidence
  int ransac_max_iterations = 2000;      // PnP RANSAC iterations
  std::string robust_loss = "huber";     // huber, cauchy or none (refinement stage)
  double robust_loss_scale_sigma = 2.0;  // robust loss knee, in sigmas
  double outlier_alpha = 0.001;          // significance of the normalised residual test
  int max_rejections = -1;               // per image; -1: up to half the observations
  double min_spread_ratio = 1e-3;        // 2nd/1st singular value of the point cloud
  bool use_control_point_sigma = true;   // propagate survey sigma into the image
  int max_solver_iterations = 100;       // Ceres iterations per solve

  // Throws std::invalid_argument naming the first invalid field.
  void Check() const;
};

enum class SolveStatus {
  kOk,
  kTooFewPoints,  // fewer usable observations than min_points
  kDegenerate,    // points (nearly) collinear, or the normal matrix is singular
  kPnpFailed,     // no initial pose could be found
  kNotConverged,  // the solver did not converge
};

const char* SolveStatusName(SolveStatus status);

struct ResectionResult {
  std::string image_name;
  SolveStatus status = SolveStatus::kOk;
  std::string message;     // human-readable reason when status != kOk
  Rigid3d world_from_cam;  // valid when status == kOk
  // [rotation error in world (rad), cam_in_world error (m)] covariance, a-priori sigma0 = 1.
  Matrix6d covariance = Matrix6d::Zero();
  int num_observations = 0;  // observations of known control points in this image
  int num_used = 0;          // not rejected
  int num_rejected = 0;
  int num_unknown_points = 0;        // observations of ids that are not control points (ignored)
  double rms_reprojection_px = 0.0;  // over the used observations, both axes
  double sigma0 = 0.0;               // a-posteriori standard deviation of unit weight
  int redundancy = 0;                // 2 * num_used - 6
  std::vector<ObservationResidual> residuals;  // every observation, used and rejected
};

// Resects one image. `observations` are all observations of this image (other images' are not
// allowed). Never throws for bad geometry: the status says what failed. Throws
// std::invalid_argument for invalid options or intrinsics.
ResectionResult ResectImage(const std::string& image_name,
                            const std::vector<ImageObservation>& observations,
                            const std::map<std::string, ControlPoint>& control_points,
                            const CameraIntrinsics& camera, const ResectionOptions& options);

}  // namespace boresight
