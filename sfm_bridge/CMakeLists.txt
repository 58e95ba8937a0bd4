# sfm_bridge: COLMAP models and AprilTag detections <-> calib types.
boresight_library(boresight_sfm_bridge DIR sfm_bridge DEPS boresight_calib apriltag::apriltag)
