# apps: the single `boresight` binary, one file per command.
boresight_library(boresight_apps DIR apps
  DEPS boresight_calib boresight_io boresight_sfm_bridge CLI11::CLI11 yaml-cpp)
add_executable(boresight main.cc)
target_link_libraries(boresight PRIVATE boresight_apps)
boresight_warnings(boresight)
target_compile_definitions(boresight_apps PUBLIC BORESIGHT_VERSION="${PROJECT_VERSION}")
