// `boresight simulate-facade`: writes a simulated façade control campaign with known truth in the
// project's input formats (control_points.csv, observations.csv, camera.yaml) plus the truth
// (truth_poses.csv, truth_points.csv) and a campaign file resect.yaml that runs it.
#include <filesystem>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>

#include "apps/command.h"
#include "apps/output_file.h"
#include "calib/sim/facade_scene.h"
#include "io/camera_yaml.h"
#include "io/control_points_io.h"
#include "io/csv_write.h"
#include "io/poses_writer.h"

namespace boresight::apps {
int RunSimulateFacade(int argc, char** argv) {
  CLI::App app{"Simulate a façade control campaign with known truth (level local ENU world).",
               "boresight simulate-facade"};
  FacadeSceneOptions options;
  std::string out;
  app.add_option("--out", out, "output folder")->required();
  app.add_option("--seed", options.seed, "random seed")->capture_default_str();
  app.add_option("--images", options.num_images, "number of photos")->capture_default_str();
  app.add_option("--points", options.num_control_points, "number of control points")
      ->capture_default_str();
  app.add_option("--blunders", options.num_blunders, "gross errors among the observations")
      ->capture_default_str();
  app.add_option("--pixel-sigma", options.pixel_sigma_px, "image noise, px (1 sigma)")
      ->capture_default_str();
  app.add_option("--control-sigma", options.control_sigma_m, "survey noise, m (1 sigma)")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  try {
    options.Check();
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitUsage;
  }
  try {
    const FacadeScene scene = SimulateFacadeScene(options);
    const std::filesystem::path folder(out);
    std::filesystem::create_directories(folder);
    WriteFileAtomically(folder / "control_points.csv",
                        [&](std::ostream& s) { WriteControlPointsCsv(s, scene.control_points); });
    WriteFileAtomically(folder / "observations.csv",
                        [&](std::ostream& s) { WriteObservationsCsv(s, scene.observations); });
    WriteFileAtomically(folder / "camera.yaml", [&](std::ostream& s) {
      CameraYamlWriteOptions yaml;
      yaml.comment =
          "true camera of the simulated campaign (seed " + std::to_string(options.seed) + ")";
      WriteCameraYaml(s, scene.camera, yaml);
    });
    std::vector<PoseRecord> truth;
    for (const SimulatedImage& image : scene.images) {
      PoseRecord p;
      p.image_name = image.name;
      p.status = "ok";
      p.source = "truth";
      p.world_from_cam = image.world_from_cam;
      truth.push_back(p);
    }
    WriteFileAtomically(folder / "truth_poses.csv",
                        [&](std::ostream& s) { WritePosesCsv(s, truth); });
    std::vector<ControlPoint> true_points;
    for (const auto& [id, x] : scene.true_points_in_world_m) {
      ControlPoint p;
      p.id = id;
      p.point_in_world_m = x;
      true_points.push_back(p);
    }
    WriteFileAtomically(folder / "truth_points.csv",
                        [&](std::ostream& s) { WriteControlPointsCsv(s, true_points); });
    WriteFileAtomically(folder / "truth_blunders.csv", [&](std::ostream& s) {
      s << "# observations of observations.csv that carry a simulated gross error\n";
      WriteCsvRecord(s, std::vector<std::string>{"image", "point_id"});
      for (size_t i : scene.blunder_indices) {
        const ImageObservation& o = scene.observations[i];
        WriteCsvRecord(s, std::vector<std::string>{o.image_name, o.point_id});
      }
    });
    WriteFileAtomically(folder / "resect.yaml", [&](std::ostream& s) {
      s << "# Campaign file for `boresight resect --config resect.yaml` (paths relative to it).\n"
        << "control: control_points.csv\n"
        << "observations: observations.csv\n"
        << "camera: camera.yaml\n"
        << "out: out\n"
        << "world_frame: local_enu\n"
        << "bundle_adjustment: true\n";
    });
    std::cout << "wrote " << scene.images.size() << " images, " << scene.control_points.size()
              << " control points, " << scene.observations.size() << " observations ("
              << scene.blunder_indices.size() << " blunders) to " << folder.string() << "\n";
    return kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace boresight::apps
