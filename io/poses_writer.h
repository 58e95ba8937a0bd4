// Writing the camera poses of `boresight resect`: poses.csv, poses.json and residuals.csv.
//
// Frames: world_from_cam maps camera (OpenCV `cam`: x right, y down, z forward) coordinates to the
// campaign's world frame; cam_in_world_m is the perspective centre in world, metres. The
// quaternion is Hamilton, written w first in columns/keys that say so (`quaternion_wxyz`).
// Omega/phi/kappa: world_from_cam_photo = Rx(omega) Ry(phi) Rz(kappa), cam_photo = x right, y up,
// z backwards, degrees. Sigmas are 1-sigma at the a-priori scale (sigma0 = 1).
// Rotation sigmas `sigma_rotation_in_world_deg` are of the small rotation error in the world frame:
// world_from_cam_true = Exp(error) * world_from_cam.
#pragma once

#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "calib/camera/camera.h"
#include "calib/estimate/observation_residual.h"
#include "calib/geometry/rigid3.h"

namespace boresight {

struct PoseRecord {
  std::string image_name;
  std::string status;   // ok, too_few_points, degenerate, pnp_failed, not_converged
  std::string message;  // why it failed
  std::string source;   // resection or bundle_adjustment
  Rigid3d world_from_cam;
  Eigen::Vector3d sigma_rotation_in_world_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_cam_in_world_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_omega_phi_kappa_rad = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  int points_used = 0;
  int points_rejected = 0;
  double rms_reprojection_px = 0.0;
  double resection_sigma0 = 0.0;  // a-posteriori sigma0 of the image's own resection
  int resection_redundancy = 0;
};

// One self-calibration term of the camera.
struct IntrinsicTerm {
  std::string name;  // f, aspect, cx, cy, k1, ...
  double value = 0.0;
  double sigma = 0.0;  // 0 when held fixed
  bool estimated = false;
};

// One adjusted point of the bundle adjustment.
struct PointRecord {
  std::string id;
  std::string role;  // fixed, weighted, free (check point) or tie
  Eigen::Vector3d point_in_world_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_in_world_m = Eigen::Vector3d::Zero();           // zero when fixed
  Eigen::Vector3d adjusted_minus_surveyed_m = Eigen::Vector3d::Zero();  // control points only
  int num_observations = 0;
};

struct ResectReport {
  std::string software_version;
  std::string world_frame;  // as declared by the campaign (local_enu, utm, target, ...)
  CameraIntrinsics camera;  // as used for the final poses (adjusted when self-calibrated)
  std::vector<IntrinsicTerm> intrinsic_terms;
  std::vector<std::vector<double>> intrinsic_correlation;  // over intrinsic_terms, row-major
  std::vector<PoseRecord> poses;
  std::vector<ObservationResidual> residuals;
  std::map<std::string, std::string> inputs;  // role -> path
  bool bundle_adjusted = false;
  double bundle_sigma0 = 0.0;
  int bundle_redundancy = 0;
  std::string bundle_message;
};

// poses.csv: one row per image (failed images too, with empty numbers and their status).
void WritePosesCsv(std::ostream& out, const std::vector<PoseRecord>& poses);
// poses.json: a conventions block, the inputs, the camera, every pose and the adjustment summary.
void WritePosesJson(std::ostream& out, const ResectReport& report);
// points.csv: every adjusted point with its role, sigma and (control points) the difference to
// its surveyed coordinates; for check points (role free) that difference is the accuracy check.
void WritePointsCsv(std::ostream& out, const std::vector<PointRecord>& points);
// residuals.csv: every observation used or rejected, with residual (observed - projected), test
// statistic and reason.
void WriteResidualsCsv(std::ostream& out, const std::vector<ObservationResidual>& residuals);

}  // namespace boresight
