// The configuration of `boresight resect`: input files, output folder and solver options.
//
// YAML keys equal the field names below; `resection:` and `bundle:` hold the keys of
// ResectionOptions and BundleAdjustmentOptions. Relative paths in a config file are relative to
// the file's folder. configs/README.md documents every key with its unit and default.
#pragma once

#include <filesystem>
#include <string>

#include "calib/estimate/bundle_adjustment.h"
#include "calib/estimate/resection.h"

namespace boresight::apps {

struct ResectJob {
  std::string control;                    // control_points.csv
  std::string observations;               // observations.csv
  std::string camera;                     // camera.yaml, or a COLMAP cameras.txt (first camera)
  std::string out;                        // output folder
  std::string world_frame = "local_enu";  // local_enu, utm, geodetic or target (recorded)
  bool bundle_adjustment = true;          // refine all images together after the resections
  bool allow_tie_points = true;           // ids that are no control point are tie points
  int num_threads = 1;                    // solver threads
  ResectionOptions resection;
  BundleAdjustmentOptions bundle;

  // Throws std::invalid_argument naming the first invalid field (paths present, options valid).
  void Check() const;
};

// Applies the YAML file at `path` onto `job` (keys not in the file keep their value).
// Throws InputError naming the file, line and key.
void ApplyResectConfig(const std::filesystem::path& path, ResectJob* job);

}  // namespace boresight::apps
