#include "calib/sim/facade_scene.h"

#include <algorithm>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "calib/geometry/angles.h"
#include "calib/geometry/rotation.h"

namespace boresight {
namespace {

// world_from_cam for a camera at centre_in_world_m looking at target_in_world_m with a level
// horizon, then turned by roll_rad about its optical axis.
Rigid3d LookAt(const Eigen::Vector3d& centre_in_world_m, const Eigen::Vector3d& target_in_world_m,
               double roll_rad) {
  const Eigen::Vector3d forward = (target_in_world_m - centre_in_world_m).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  Eigen::Matrix3d world_from_cam;
  world_from_cam << right, down, forward;
  return {world_from_cam * RotZ(roll_rad), centre_in_world_m};
}

}  // namespace

CameraIntrinsics FacadeSceneOptions::DefaultCamera() {
  CameraIntrinsics camera;
  camera.width_px = 4288;
  camera.height_px = 2848;
  camera.fx_px = 3650.0;
  camera.fy_px = 3650.0;
  camera.cx_px = 2150.3;
  camera.cy_px = 1418.7;
  camera.k1 = -0.085;
  camera.k2 = 0.11;
  camera.p1 = 0.0004;
  camera.p2 = -0.0002;
  camera.k3 = 0.0;
  return camera;
}

void FacadeSceneOptions::Check() const {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("facade scene options: " + what);
  };
  if (num_images < 1) fail("num_images must be at least 1");
  if (num_control_points < 4) fail("num_control_points must be at least 4");
  if (!(facade_width_m > 0.0 && facade_height_m > 0.0)) fail("the façade must have a size");
  if (!(facade_relief_m >= 0.0)) fail("facade_relief_m must not be negative");
  if (!(min_distance_m > facade_relief_m && max_distance_m >= min_distance_m)) {
    fail("need facade_relief_m < min_distance_m <= max_distance_m");
  }
  if (!(pixel_sigma_px >= 0.0)) fail("pixel_sigma_px must not be negative");
  if (!(control_sigma_m >= 0.0)) fail("control_sigma_m must not be negative");
  if (num_blunders < 0) fail("num_blunders must not be negative");
  if (!(blunder_min_px > 0.0 && blunder_max_px >= blunder_min_px)) {
    fail("need 0 < blunder_min_px <= blunder_max_px");
  }
  if (!(camera.width_px > 0 && camera.height_px > 0 && camera.fx_px > 0.0 && camera.fy_px > 0.0)) {
    fail("camera needs a positive size and focal length");
  }
}

FacadeScene SimulateFacadeScene(const FacadeSceneOptions& options) {
  options.Check();
  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };

  FacadeScene scene;
  scene.camera = options.camera;

  // Control points: a jittered grid over the façade, so that every part of it is covered.
  const int columns = std::max(
      2, static_cast<int>(std::round(std::sqrt(options.num_control_points * options.facade_width_m /
                                               options.facade_height_m))));
  const int rows = (options.num_control_points + columns - 1) / columns;
  for (int i = 0; i < options.num_control_points; ++i) {
    const int column = i % columns;
    const int row = i / columns;
    const double x = options.facade_width_m * ((column + uniform(0.15, 0.85)) / columns - 0.5);
    const double z = options.facade_height_m * ((row + uniform(0.15, 0.85)) / rows);
    const double y = uniform(0.0, options.facade_relief_m);
    char id[16];
    std::snprintf(id, sizeof(id), "CP%03d", i + 1);
    const Eigen::Vector3d truth(x, y, z);
    scene.true_points_in_world_m[id] = truth;
    ControlPoint point;
    point.id = id;
    point.has_sigma = options.control_sigma_m > 0.0;
    point.sigma_in_world_m = Eigen::Vector3d::Constant(options.control_sigma_m);
    point.point_in_world_m =
        truth + options.control_sigma_m * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    scene.control_points.push_back(point);
  }

  // Cameras: spread along the façade, looking at a point near its middle.
  for (int i = 0; i < options.num_images; ++i) {
    const double distance_m = uniform(options.min_distance_m, options.max_distance_m);
    const double azimuth_rad =
        RadFromDeg(uniform(-options.max_oblique_deg, options.max_oblique_deg));
    const Eigen::Vector3d target(uniform(-0.2, 0.2) * options.facade_width_m,
                                 0.5 * options.facade_relief_m,
                                 uniform(0.3, 0.6) * options.facade_height_m);
    const Eigen::Vector3d centre(target.x() - distance_m * std::sin(azimuth_rad),
                                 -distance_m * std::cos(azimuth_rad),
                                 options.camera_height_m + uniform(-options.camera_height_spread_m,
                                                                   options.camera_height_spread_m));
    const double roll_rad = RadFromDeg(uniform(-options.max_roll_deg, options.max_roll_deg));
    char name[32];
    std::snprintf(name, sizeof(name), "IMG_%04d.JPG", i + 1);
    scene.images.push_back({name, LookAt(centre, target, roll_rad)});
  }

  // Observations of every control point each camera sees.
  const std::array<double, kNumIntrinsics> params = options.camera.ToParams();
  for (const SimulatedImage& image : scene.images) {
    const Rigid3d cam_from_world = image.world_from_cam.Inverse();
    for (const ControlPoint& point : scene.control_points) {
      const Eigen::Vector3d point_in_cam =
          cam_from_world * scene.true_points_in_world_m.at(point.id);
      Eigen::Vector2d pixel_px;
      if (!ProjectPointInCam(params.data(), point_in_cam.data(), pixel_px.data())) continue;
      if (!options.camera.ContainsPixel(pixel_px)) continue;
      ImageObservation observation;
      observation.image_name = image.name;
      observation.point_id = point.id;
      observation.pixel_px =
          pixel_px + options.pixel_sigma_px * Eigen::Vector2d(normal(rng), normal(rng));
      observation.sigma_px = options.pixel_sigma_px;
      observation.has_sigma = options.pixel_sigma_px > 0.0;
      scene.observations.push_back(observation);
    }
  }

  // Blunders: distinct observations pushed by a random offset.
  std::vector<size_t> order(scene.observations.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  const size_t num_blunders = std::min(order.size(), static_cast<size_t>(options.num_blunders));
  for (size_t i = 0; i < num_blunders; ++i) {
    const double size_px = uniform(options.blunder_min_px, options.blunder_max_px);
    const double direction_rad = uniform(0.0, 2.0 * kPi);
    scene.observations[order[i]].pixel_px +=
        size_px * Eigen::Vector2d(std::cos(direction_rad), std::sin(direction_rad));
    scene.blunder_indices.push_back(order[i]);
  }
  std::sort(scene.blunder_indices.begin(), scene.blunder_indices.end());
  return scene;
}

}  // namespace boresight
