// Reading and writing camera.yaml: the intrinsics of one camera, pinhole with Brown-Conrady
// distortion in OpenCV order.
//
//   model: opencv        # required, the only model of this file
//   width_px: 6000       # image size in pixels, integers > 0
//   height_px: 4000
//   fx_px: 3021.5        # focal lengths in pixels, > 0
//   fy_px: 3021.5
//   cx_px: 2999.5        # principal point in pixels, centre of the top-left pixel at (0, 0)
//   cy_px: 1999.5
//   k1: -0.12            # distortion, dimensionless; each of k1, k2, p1, p2, k3 defaults to 0
//   k2: 0.05
//   p1: 0
//   p2: 0
//   k3: 0
//
// Frame `cam` (OpenCV): x right, y down, z along the optical axis; camera.h gives the projection.
// Numbers are parsed strictly (number_text.h). Every problem throws an InputError naming the
// source, the line (node.Mark().line + 1; 0 for a missing key) and the key: YAML syntax errors,
// unknown or duplicate keys, a model other than opencv, values that are empty, not numbers, not
// finite, not integers (sizes) or not positive (sizes, focal lengths).
#pragma once

#include <filesystem>
#include <istream>
#include <map>
#include <ostream>
#include <string>

#include "calib/camera/camera.h"

namespace boresight {

// Reads camera.yaml from `in`; `source_name` names it in messages.
CameraIntrinsics ReadCameraYaml(std::istream& in, const std::string& source_name);
// Same, from a file; the path as given names it in messages.
CameraIntrinsics ReadCameraYaml(const std::filesystem::path& path);

struct CameraYamlWriteOptions {
  std::string comment;  // written first as '#' lines (one per line of the text); empty: none
  std::map<std::string, double> sigma_by_key;  // 1-sigma of fx_px ... k3 (the key's unit), >= 0
};

// Writes camera.yaml: the comment, a comment block with the conventions, then every key above with
// the shortest text that reads back to the same double, so ReadCameraYaml(WriteCameraYaml(c)) == c
// exactly. A sigma is written as a trailing comment ("fx_px: 3021.5  # sigma 0.8"), which the
// reader ignores. Throws std::invalid_argument when the camera would not read back (size or focal
// length not positive, a value not finite) or a sigma key is unknown or its value negative or not
// finite, and std::runtime_error when the stream fails.
void WriteCameraYaml(std::ostream& out, const CameraIntrinsics& camera,
                     const CameraYamlWriteOptions& options = {});

}  // namespace boresight
