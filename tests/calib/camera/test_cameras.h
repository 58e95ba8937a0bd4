// Cameras and random points shared by the camera tests. Pixels: centre of the top-left pixel at
// (0, 0); points in `cam` (x right, y down, z forward), metres.
#pragma once

#include <random>
#include <vector>

#include <Eigen/Core>

#include "calib/camera/camera.h"

namespace boresight::testing {

// A 24 Mpx DSLR with a 24 mm-class lens: mild barrel distortion, all five coefficients set.
inline CameraIntrinsics DslrCamera() {
  CameraIntrinsics camera;
  camera.width_px = 6000;
  camera.height_px = 4000;
  camera.fx_px = 5203.7;
  camera.fy_px = 5198.2;
  camera.cx_px = 2995.31;
  camera.cy_px = 2004.12;
  camera.k1 = -0.1192;
  camera.k2 = 0.0935;
  camera.p1 = 4.1e-4;
  camera.p2 = -2.6e-4;
  camera.k3 = -0.0213;
  return camera;
}

// A wide-angle action camera: strong barrel distortion (about 25 % at the corners).
inline CameraIntrinsics WideCamera() {
  CameraIntrinsics camera;
  camera.width_px = 4000;
  camera.height_px = 3000;
  camera.fx_px = 2300.0;
  camera.fy_px = 2301.5;
  camera.cx_px = 2003.4;
  camera.cy_px = 1496.8;
  camera.k1 = -0.25;
  camera.k2 = 0.06;
  camera.p1 = 1.1e-3;
  camera.p2 = -4.8e-4;
  camera.k3 = -0.004;
  return camera;
}

// Random points in front of the camera whose undistorted normalised coordinates span `extent`
// times the distortion-free field of view, at depths 0.5 .. 100 m. Fixed seed per call.
inline std::vector<Eigen::Vector3d> RandomPointsInCam(const CameraIntrinsics& camera, int count,
                                                      unsigned seed, double extent = 1.0) {
  std::mt19937 generator(seed);
  const double half_x = extent * 0.5 * camera.width_px / camera.fx_px;
  const double half_y = extent * 0.5 * camera.height_px / camera.fy_px;
  std::uniform_real_distribution<double> x_distribution(-half_x, half_x);
  std::uniform_real_distribution<double> y_distribution(-half_y, half_y);
  std::uniform_real_distribution<double> z_distribution(0.5, 100.0);
  std::vector<Eigen::Vector3d> points;
  points.reserve(count);
  for (int i = 0; i < count; ++i) {
    const double z_m = z_distribution(generator);
    points.emplace_back(x_distribution(generator) * z_m, y_distribution(generator) * z_m, z_m);
  }
  return points;
}

}  // namespace boresight::testing
