# calib: the mathematics. Knows nothing of files, YAML or the command line.
boresight_library(boresight_calib DIR calib
  DEPS Eigen3::Eigen Ceres::ceres opencv_core opencv_calib3d PkgConfig::GEOGRAPHICLIB)
