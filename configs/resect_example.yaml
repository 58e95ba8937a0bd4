# Example campaign file for `boresight resect`, run on the simulated façade campaign of
# datasets/facade_example/:
#
#   boresight resect --config configs/resect_example.yaml
#
# Every key the command knows is listed below with its default value, so this file behaves
# exactly like a file that holds only the four paths. configs/README.md explains each key.
# Rules: unknown keys are errors; relative paths are relative to the folder of this file;
# options given on the command line (--control, --observations, --camera, --out,
# --self-calibrate, --no-bundle-adjustment, --threads) override the values here.
# Booleans are written true or false; lists as [a, b] or as one comma-separated string "a,b".

# --- Inputs and output (required) --------------------------------------------------------------
# Surveyed control points: id,x_m,y_m,z_m[,sigma_x_m,sigma_y_m,sigma_z_m], world frame, metres.
control: ../datasets/facade_example/control_points.csv
# Image measurements: image,point_id,u_px,v_px[,sigma_px]; centre of the top-left pixel = (0, 0).
observations: ../datasets/facade_example/observations.csv
# Camera intrinsics (camera.yaml, OpenCV order), or a COLMAP cameras.txt (first camera used).
camera: ../datasets/facade_example/camera.yaml
# Output folder for poses.csv, poses.json, residuals.csv and camera.yaml (created if missing).
out: ../out/facade_example

# --- Campaign ----------------------------------------------------------------------------------
# Kind of world frame of the control points: local_enu, utm, geodetic or target. Recorded in the
# outputs; the coordinates must be Cartesian metres.
world_frame: local_enu
# Adjust all images together after the per-image resections.
bundle_adjustment: true
# Observed ids that are no control point are tie points (they must be seen in >= 2 images).
allow_tie_points: true
# Solver threads of the bundle adjustment (>= 1).
num_threads: 1

# --- Per-image resection -----------------------------------------------------------------------
resection:
  # Fewer observations of control points than this: the image fails (too_few_points). >= 4.
  min_points: 6
  # Pixel sigma (px, 1 sigma per axis) of observations without a sigma_px value.
  default_sigma_px: 1.0
  # PnP RANSAC: inlier threshold (px), confidence (0..1) and iteration limit.
  ransac_threshold_px: 8.0
  ransac_confidence: 0.9999
  ransac_max_iterations: 2000
  # Robust loss of the refinement: huber, cauchy or none; its knee in sigmas.
  robust_loss: huber
  robust_loss_scale_sigma: 2.0
  # Significance of the normalised residual test; threshold sqrt(-2 ln alpha) = 3.72 here.
  outlier_alpha: 0.001
  # Most observations rejected per image; -1: up to half of them.
  max_rejections: -1
  # Below this ratio of the 2nd to the 1st singular value the points count as collinear.
  min_spread_ratio: 0.001
  # Propagate the control points' survey sigmas into the image weights.
  use_control_point_sigma: true
  # Ceres iterations per solve.
  max_solver_iterations: 100

# --- Bundle adjustment -------------------------------------------------------------------------
bundle:
  # Intrinsics to estimate, any of f, aspect, cx, cy, k1, k2, p1, p2, k3 (e.g. [f, cx, cy, k1, k2]).
  self_calibrate: []
  # Role of every control point: weighted (surveyed value with its sigma), fixed, or free
  # (check point, estimated from the images only).
  control_point_mode: weighted
  # Ids held fixed / used as check points whatever control_point_mode says (free wins).
  fixed_points: []
  free_points: []
  # Sigma (m, per axis) of weighted control points without sigma columns.
  default_control_point_sigma_m: 0.005
  # Pixel sigma (px) of observations without a sigma_px value.
  default_sigma_px: 1.0
  # Robust loss of the rejection rounds: huber, cauchy or none; its knee in sigmas.
  robust_loss: huber
  robust_loss_scale_sigma: 2.0
  # Reject observations whose |residual| / sigma_px exceeds this, in each round.
  outlier_threshold_sigma: 4.0
  # Robust solve + rejection rounds before the final least-squares solve (0: none).
  max_outlier_rounds: 3
  # Ceres iterations per solve.
  max_iterations: 200
  # Compute the covariances of poses, points and intrinsics (false: sigmas are written as 0).
  compute_covariance: true
