# io: every file format. Uses calib's value types, never its solvers.
boresight_library(boresight_io DIR io
  DEPS boresight_calib yaml-cpp nlohmann_json::nlohmann_json PkgConfig::EXIV2)
