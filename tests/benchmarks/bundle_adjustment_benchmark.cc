// Wall time of RunBundleAdjustment on simulated façade campaigns of 33 and 500 images.
//
// Scenes: 0.5 px pixel noise, 3 mm survey sigma (weighted control points), one blunder per ~16
// images; every image sees ~20-50 control points (counters report the exact numbers). The
// 33-image campaign is the default 30 m x 12 m façade with 50 points; the 500-image one a
// 150 m x 12 m façade with 250 points (the same density; points that no image sees are left out).
// Initial poses come from ResectImage of every image, computed once outside the timing.
// Variants: fixed intrinsics with covariance (the default options), the same without covariance
// (so that solve and covariance can be told apart), and self-calibration of f, cx, cy, k1, k2
// from perturbed intrinsics (f + 2 %, cx + 12 px, cy - 9 px, k1 = k2 = 0) with covariance.
// The timed region is one RunBundleAdjustment call: outlier rounds, final solve, covariance.
#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#include "calib/estimate/bundle_adjustment.h"
#include "calib/estimate/resection.h"
#include "calib/sim/facade_scene.h"

namespace boresight {
namespace {

struct BundleCase {
  BundleAdjustmentInput input;
  int min_points_per_image = 0;
  int max_points_per_image = 0;
  double mean_points_per_image = 0.0;
};

FacadeSceneOptions SceneOptions(int num_images) {
  FacadeSceneOptions options;
  options.num_images = num_images;
  options.num_blunders = std::max(1, num_images / 16);
  options.seed = 3;
  if (num_images <= 100) {
    options.facade_width_m = 30.0;
    options.num_control_points = 50;
  } else {
    options.facade_width_m = 150.0;
    options.num_control_points = 250;
  }
  return options;
}

// The intrinsics the adjustment starts from: the truth, or a perturbed copy to self-calibrate.
CameraIntrinsics StartCamera(const CameraIntrinsics& truth, bool self_calibrate) {
  CameraIntrinsics start = truth;
  if (self_calibrate) {
    start.fx_px *= 1.02;
    start.fy_px *= 1.02;
    start.cx_px += 12.0;
    start.cy_px -= 9.0;
    start.k1 = 0.0;
    start.k2 = 0.0;
  }
  return start;
}

BundleCase MakeCase(int num_images, bool self_calibrate) {
  const FacadeScene scene = SimulateFacadeScene(SceneOptions(num_images));
  BundleCase out;
  out.input.camera = StartCamera(scene.camera, self_calibrate);
  out.input.observations = scene.observations;
  std::map<std::string, std::vector<ImageObservation>> by_image;
  std::set<std::string> observed;
  for (const ImageObservation& o : scene.observations) {
    by_image[o.image_name].push_back(o);
    observed.insert(o.point_id);
  }
  for (const ControlPoint& p : scene.control_points) {
    if (observed.count(p.id) != 0) out.input.control_points[p.id] = p;
  }
  out.min_points_per_image = static_cast<int>(scene.observations.size());
  for (const SimulatedImage& image : scene.images) {
    const std::vector<ImageObservation>& own = by_image[image.name];
    const int count = static_cast<int>(own.size());
    out.min_points_per_image = std::min(out.min_points_per_image, count);
    out.max_points_per_image = std::max(out.max_points_per_image, count);
    const ResectionResult r =
        ResectImage(image.name, own, out.input.control_points, out.input.camera, {});
    if (r.status != SolveStatus::kOk) {
      throw std::runtime_error("resection of " + image.name + " failed: " + r.message);
    }
    out.input.images.push_back({image.name, r.world_from_cam});
  }
  out.mean_points_per_image =
      static_cast<double>(scene.observations.size()) / static_cast<double>(scene.images.size());
  return out;
}

const BundleCase& CachedCase(int num_images, bool self_calibrate) {
  static std::map<std::pair<int, bool>, BundleCase> cases;
  const auto key = std::make_pair(num_images, self_calibrate);
  auto found = cases.find(key);
  if (found == cases.end()) found = cases.emplace(key, MakeCase(num_images, self_calibrate)).first;
  return found->second;
}

// Arguments: number of images, self-calibration (0/1), covariance (0/1).
void BM_BundleAdjustment(benchmark::State& state) {
  const int num_images = static_cast<int>(state.range(0));
  const bool self_calibrate = state.range(1) != 0;
  BundleAdjustmentOptions options;
  options.compute_covariance = state.range(2) != 0;
  if (self_calibrate) options.self_calibrate = {"f", "cx", "cy", "k1", "k2"};
  const BundleCase* c = nullptr;
  try {
    c = &CachedCase(num_images, self_calibrate);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  BundleAdjustmentResult last;
  for (auto _ : state) {
    last = RunBundleAdjustment(c->input, options);
    benchmark::DoNotOptimize(last);
  }
  if (!last.success) {
    state.SkipWithError(("the adjustment failed: " + last.message).c_str());
    return;
  }
  state.counters["images"] = static_cast<double>(c->input.images.size());
  state.counters["points"] = static_cast<double>(c->input.control_points.size());
  state.counters["observations"] = static_cast<double>(c->input.observations.size());
  state.counters["pts_per_img_min"] = c->min_points_per_image;
  state.counters["pts_per_img_mean"] = c->mean_points_per_image;
  state.counters["pts_per_img_max"] = c->max_points_per_image;
  state.counters["parameters"] = last.num_parameters;
  state.counters["ceres_iterations"] = last.num_iterations;
  state.counters["rejected"] = last.num_rejected;
  state.counters["sigma0"] = last.sigma0;
}

BENCHMARK(BM_BundleAdjustment)
    ->ArgNames({"images", "self_calib", "covariance"})
    ->Args({33, 0, 1})
    ->Args({33, 0, 0})
    ->Args({33, 1, 1})
    ->Unit(benchmark::kMillisecond);

BENCHMARK(BM_BundleAdjustment)
    ->ArgNames({"images", "self_calib", "covariance"})
    ->Args({500, 0, 1})
    ->Args({500, 0, 0})
    ->Args({500, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace boresight

BENCHMARK_MAIN();
