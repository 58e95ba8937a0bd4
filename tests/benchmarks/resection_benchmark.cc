// Throughput of single-image resection (ResectImage): PnP RANSAC, robust refinement and data
// snooping of one photo with exactly 50 observed control points, on a simulated façade.
//
// Variants: pixel noise (0.5 px, survey sigma 3 mm) with 2 blunders in every image, so data
// snooping rejects two observations (three adjustments); and noise-free (one adjustment, nothing
// rejected). Scene generation and the choice of the 50 points are outside the timed loop; every
// iteration resects the next image of the scene. Reports items_per_second = resections per second.
#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "calib/estimate/resection.h"
#include "calib/geometry/angles.h"
#include "calib/sim/facade_scene.h"

namespace boresight {
namespace {

constexpr int kPointsPerImage = 50;
constexpr int kBlundersPerImage = 2;
constexpr int kNumImages = 16;

struct ResectionCase {
  CameraIntrinsics camera;
  std::map<std::string, ControlPoint> control_points;
  std::vector<std::string> image_names;
  std::vector<std::vector<ImageObservation>> observations;  // exactly 50 per image
};

// A façade with 400 control points (each image sees well over 50), of which every image keeps
// 50 chosen at random; with noise, 2 of those 50 are pushed by 15-40 px.
ResectionCase MakeCase(bool noisy) {
  FacadeSceneOptions options;
  options.num_images = kNumImages;
  options.num_control_points = 400;
  options.num_blunders = 0;  // placed below, per image
  options.pixel_sigma_px = noisy ? 0.5 : 0.0;
  options.control_sigma_m = noisy ? 0.003 : 0.0;
  options.seed = 7;
  const FacadeScene scene = SimulateFacadeScene(options);

  ResectionCase out;
  out.camera = scene.camera;
  for (const ControlPoint& p : scene.control_points) out.control_points[p.id] = p;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const SimulatedImage& image : scene.images) {
    std::vector<ImageObservation> own;
    for (const ImageObservation& o : scene.observations) {
      if (o.image_name == image.name) own.push_back(o);
    }
    if (static_cast<int>(own.size()) < kPointsPerImage) {
      throw std::runtime_error(image.name + " sees only " + std::to_string(own.size()) + " points");
    }
    std::shuffle(own.begin(), own.end(), rng);
    own.resize(kPointsPerImage);
    if (noisy) {
      for (int i = 0; i < kBlundersPerImage; ++i) {
        const double size_px = 15.0 + 25.0 * unit(rng);
        const double direction_rad = 2.0 * kPi * unit(rng);
        own[static_cast<size_t>(i)].pixel_px +=
            size_px * Eigen::Vector2d(std::cos(direction_rad), std::sin(direction_rad));
      }
    }
    out.image_names.push_back(image.name);
    out.observations.push_back(std::move(own));
  }
  return out;
}

const ResectionCase& CachedCase(bool noisy) {
  static const ResectionCase noisy_case = MakeCase(true);
  static const ResectionCase clean_case = MakeCase(false);
  return noisy ? noisy_case : clean_case;
}

void BM_Resection50Points(benchmark::State& state) {
  const bool noisy = state.range(0) != 0;
  const ResectionCase& c = CachedCase(noisy);
  const ResectionOptions options;
  // Untimed check that every image resects and rejects what it should.
  const int expected_rejections = noisy ? kBlundersPerImage : 0;
  for (size_t i = 0; i < c.image_names.size(); ++i) {
    const ResectionResult r =
        ResectImage(c.image_names[i], c.observations[i], c.control_points, c.camera, options);
    if (r.status != SolveStatus::kOk || r.num_observations != kPointsPerImage ||
        r.num_rejected != expected_rejections) {
      state.SkipWithError((c.image_names[i] + ": " + SolveStatusName(r.status) + ", " +
                           std::to_string(r.num_rejected) + " rejected " + r.message)
                              .c_str());
      return;
    }
  }
  size_t next = 0;
  for (auto _ : state) {
    ResectionResult r =
        ResectImage(c.image_names[next], c.observations[next], c.control_points, c.camera, options);
    benchmark::DoNotOptimize(r);
    next = (next + 1) % c.image_names.size();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.counters["points_per_image"] = kPointsPerImage;
  state.counters["blunders_per_image"] = expected_rejections;
}

BENCHMARK(BM_Resection50Points)->ArgName("noisy_with_blunders")->Arg(1)->Arg(0);

}  // namespace
}  // namespace boresight

BENCHMARK_MAIN();
