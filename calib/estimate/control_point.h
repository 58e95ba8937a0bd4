// Value types of a control campaign: surveyed control points and their image observations.
//
// Frames and units: control points are in the campaign's `world` frame, metres; pixels follow the
// project convention (centre of the top-left pixel at (0, 0)).
#pragma once

#include <string>

#include <Eigen/Core>

namespace boresight {

struct ControlPoint {
  std::string id;                                              // free-form identifier
  Eigen::Vector3d point_in_world_m = Eigen::Vector3d::Zero();  // surveyed coordinates
  Eigen::Vector3d sigma_in_world_m = Eigen::Vector3d::Zero();  // 1-sigma per axis, when known
  bool has_sigma = false;                                      // false: sigma columns absent
};

struct ImageObservation {
  std::string image_name;                              // image file name, no folder
  std::string point_id;                                // ControlPoint::id (or a tie point id)
  Eigen::Vector2d pixel_px = Eigen::Vector2d::Zero();  // measured image position
  double sigma_px = 0.0;                               // 1-sigma per axis, when known
  bool has_sigma = false;                              // false: sigma column absent
  int source_line = 0;                                 // line in the observations file, 0 = none
};

}  // namespace boresight
