// A simulated façade control campaign with known truth: surveyed control points on a building
// front, hand-held camera poses looking at it, and noisy image observations with a few blunders.
//
// World frame: a level local ENU frame (x east, y north, z up, metres). The façade faces south:
// it spans x in [-width/2, width/2], z in [0, height], and lies at y in [0, relief] (pillars,
// window recesses). Cameras stand south of it (y < 0) at hand height and look north at it,
// obliquely. Camera frame: OpenCV `cam`. Physics only: writers live in io/.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "calib/camera/camera.h"
#include "calib/estimate/control_point.h"
#include "calib/geometry/rigid3.h"

namespace boresight {

struct FacadeSceneOptions {
  int num_images = 24;            // photos
  int num_control_points = 40;    // surveyed points on the façade
  double facade_width_m = 30.0;   // extent along east
  double facade_height_m = 12.0;  // extent up
  double facade_relief_m = 0.6;   // depth of pillars and recesses (north)
  double min_distance_m = 10.0;   // camera distance from the façade
  double max_distance_m = 22.0;
  double camera_height_m = 1.6;         // mean height of the camera above the façade's foot
  double camera_height_spread_m = 0.4;  // +- uniform
  double max_oblique_deg = 35.0;        // camera azimuth off the façade normal, +-
  double max_roll_deg = 8.0;            // rotation about the optical axis, +-
  CameraIntrinsics camera = DefaultCamera();
  double pixel_sigma_px = 0.5;     // image measurement noise, 1 sigma
  double control_sigma_m = 0.003;  // survey noise, 1 sigma per axis (0: exact, no sigma)
  int num_blunders = 2;            // gross errors among the observations
  double blunder_min_px = 15.0;    // size of a gross error
  double blunder_max_px = 40.0;
  std::uint32_t seed = 1;  // random seed: the same seed gives the same scene

  // A Nikon D-class DSLR at 24 mm: 4288 x 2848 px, f = 3650 px, mild barrel distortion.
  static CameraIntrinsics DefaultCamera();
  // Throws std::invalid_argument naming the first invalid field.
  void Check() const;
};

struct SimulatedImage {
  std::string name;        // IMG_0001.JPG, ...
  Rigid3d world_from_cam;  // truth
};

struct FacadeScene {
  CameraIntrinsics camera;                   // true intrinsics
  std::vector<ControlPoint> control_points;  // as surveyed (truth + survey noise), with sigma
  std::map<std::string, Eigen::Vector3d> true_points_in_world_m;
  std::vector<SimulatedImage> images;
  std::vector<ImageObservation> observations;  // noisy, with blunders
  std::vector<size_t> blunder_indices;         // into observations
};

// Builds the scene. Deterministic for a given options.seed.
FacadeScene SimulateFacadeScene(const FacadeSceneOptions& options);

}  // namespace boresight
