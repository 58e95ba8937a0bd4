#include "sfm_bridge/colmap_camera.h"

#include <array>
#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "calib/camera/intrinsics_validation.h"

namespace boresight {
namespace {

struct ColmapModel {
  std::string_view name;
  std::string_view params_info;  // COLMAP's parameter names, in order
  int num_params;
  bool maps_onto_project_model;
};

// COLMAP's camera models 0..10 (src/colmap/sensor/models.h; COLMAP 3.8 in Debian 12).
constexpr std::array<ColmapModel, 11> kColmapModels = {{
    {"SIMPLE_PINHOLE", "f, cx, cy", 3, true},
    {"PINHOLE", "fx, fy, cx, cy", 4, true},
    {"SIMPLE_RADIAL", "f, cx, cy, k", 4, true},
    {"RADIAL", "f, cx, cy, k1, k2", 5, true},
    {"OPENCV", "fx, fy, cx, cy, k1, k2, p1, p2", 8, true},
    {"OPENCV_FISHEYE", "fx, fy, cx, cy, k1, k2, k3, k4", 8, false},
    {"FULL_OPENCV", "fx, fy, cx, cy, k1, k2, p1, p2, k3, k4, k5, k6", 12, true},
    {"FOV", "fx, fy, cx, cy, omega", 5, false},
    {"SIMPLE_RADIAL_FISHEYE", "f, cx, cy, k", 4, false},
    {"RADIAL_FISHEYE", "f, cx, cy, k1, k2", 5, false},
    {"THIN_PRISM_FISHEYE", "fx, fy, cx, cy, k1, k2, p1, p2, k3, k4, sx1, sy1", 12, false},
}};

const ColmapModel* FindModel(std::string_view name) {
  for (const ColmapModel& model : kColmapModels) {
    if (model.name == name) return &model;
  }
  return nullptr;
}

std::string ModelNames(bool only_mapping) {
  std::string names;
  for (const ColmapModel& model : kColmapModels) {
    if (only_mapping && !model.maps_onto_project_model) continue;
    if (!names.empty()) names += ", ";
    names += model.name;
  }
  return names;
}

// Shortest text that reads back to the same double.
std::string FormatDouble(double value) {
  char buffer[64];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

// Whole-token parses; false when the token is not entirely the number.
template <typename Integer>
bool ParseInteger(std::string_view token, Integer* value) {
  if (token.empty()) return false;
  const std::from_chars_result result =
      std::from_chars(token.data(), token.data() + token.size(), *value);
  return result.ec == std::errc() && result.ptr == token.data() + token.size();
}

bool ParseFiniteDouble(std::string_view token, double* value) {
  if (token.empty()) return false;
  const std::from_chars_result result =
      std::from_chars(token.data(), token.data() + token.size(), *value);
  return result.ec == std::errc() && result.ptr == token.data() + token.size() &&
         std::isfinite(*value);
}

std::vector<std::string_view> SplitWhitespace(std::string_view line) {
  std::vector<std::string_view> tokens;
  size_t position = 0;
  const auto is_space = [](char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
  };
  while (position < line.size()) {
    while (position < line.size() && is_space(line[position])) ++position;
    const size_t start = position;
    while (position < line.size() && !is_space(line[position])) ++position;
    if (position > start) tokens.push_back(line.substr(start, position - start));
  }
  return tokens;
}

[[noreturn]] void ThrowAtLine(const std::string& source_name, int line_number,
                              const std::string& reason) {
  throw std::runtime_error(source_name + ":" + std::to_string(line_number) + ": " + reason);
}

std::string CameraLabel(const ColmapCamera& camera) {
  return "COLMAP camera " + std::to_string(camera.camera_id) + " (" + camera.model + ")";
}

// Empty when the camera would be written and read back unchanged, else the reason.
std::string WriteProblem(const ColmapCamera& camera) {
  const ColmapModel* model = FindModel(camera.model);
  if (model == nullptr) return "unknown camera model '" + camera.model + "'";
  if (static_cast<int>(camera.params.size()) != model->num_params) {
    return "model " + camera.model + " takes " + std::to_string(model->num_params) +
           " parameters, got " + std::to_string(camera.params.size());
  }
  if (camera.width_px <= 0 || camera.height_px <= 0) {
    return "image size " + std::to_string(camera.width_px) + " x " +
           std::to_string(camera.height_px) + " px is not positive";
  }
  for (size_t i = 0; i < camera.params.size(); ++i) {
    if (!std::isfinite(camera.params[i])) {
      return "parameter " + std::to_string(i + 1) + " is not finite";
    }
  }
  return "";
}

}  // namespace

std::optional<int> ColmapModelNumParams(std::string_view model) {
  const ColmapModel* found = FindModel(model);
  if (found == nullptr) return std::nullopt;
  return found->num_params;
}

std::vector<ColmapCamera> ReadColmapCamerasText(std::istream& input,
                                                const std::string& source_name) {
  std::vector<ColmapCamera> cameras;
  std::map<uint32_t, int> line_by_camera_id;
  std::string line;
  int line_number = 0;
  while (std::getline(input, line)) {
    ++line_number;
    const std::vector<std::string_view> tokens = SplitWhitespace(line);
    if (tokens.empty() || tokens.front().front() == '#') continue;
    if (tokens.size() < 4) {
      ThrowAtLine(source_name, line_number,
                  "expected CAMERA_ID MODEL WIDTH HEIGHT PARAMS[], got " +
                      std::to_string(tokens.size()) + " field(s)");
    }
    ColmapCamera camera;
    if (!ParseInteger(tokens[0], &camera.camera_id)) {
      ThrowAtLine(source_name, line_number,
                  "camera id '" + std::string(tokens[0]) + "' is not an unsigned 32-bit integer");
    }
    camera.model = std::string(tokens[1]);
    const ColmapModel* model = FindModel(camera.model);
    if (model == nullptr) {
      ThrowAtLine(source_name, line_number,
                  "camera " + std::to_string(camera.camera_id) + ": unknown camera model '" +
                      camera.model + "' (COLMAP models: " + ModelNames(false) + ")");
    }
    if (!ParseInteger(tokens[2], &camera.width_px) || camera.width_px <= 0) {
      ThrowAtLine(source_name, line_number,
                  "camera " + std::to_string(camera.camera_id) + ": width '" +
                      std::string(tokens[2]) + "' is not a positive integer");
    }
    if (!ParseInteger(tokens[3], &camera.height_px) || camera.height_px <= 0) {
      ThrowAtLine(source_name, line_number,
                  "camera " + std::to_string(camera.camera_id) + ": height '" +
                      std::string(tokens[3]) + "' is not a positive integer");
    }
    const int num_params = static_cast<int>(tokens.size()) - 4;
    if (num_params != model->num_params) {
      ThrowAtLine(source_name, line_number,
                  "camera " + std::to_string(camera.camera_id) + ": model " + camera.model +
                      " takes " + std::to_string(model->num_params) + " parameters (" +
                      std::string(model->params_info) + "), got " + std::to_string(num_params));
    }
    camera.params.resize(num_params);
    for (int i = 0; i < num_params; ++i) {
      if (!ParseFiniteDouble(tokens[4 + i], &camera.params[i])) {
        ThrowAtLine(source_name, line_number,
                    "camera " + std::to_string(camera.camera_id) + ": parameter " +
                        std::to_string(i + 1) + " '" + std::string(tokens[4 + i]) +
                        "' is not a finite number");
      }
    }
    const auto [existing, inserted] = line_by_camera_id.emplace(camera.camera_id, line_number);
    if (!inserted) {
      ThrowAtLine(source_name, line_number,
                  "duplicate camera id " + std::to_string(camera.camera_id) +
                      " (first defined on line " + std::to_string(existing->second) + ")");
    }
    cameras.push_back(std::move(camera));
  }
  if (input.bad()) {
    throw std::runtime_error(source_name + ": read error after line " +
                             std::to_string(line_number));
  }
  return cameras;
}

void WriteColmapCamerasText(std::ostream& output, const std::vector<ColmapCamera>& cameras) {
  std::set<uint32_t> camera_ids;
  for (const ColmapCamera& camera : cameras) {
    const std::string problem = WriteProblem(camera);
    if (!problem.empty()) {
      throw std::invalid_argument("cannot write " + CameraLabel(camera) + ": " + problem);
    }
    if (!camera_ids.insert(camera.camera_id).second) {
      throw std::invalid_argument("cannot write " + CameraLabel(camera) + ": duplicate camera id");
    }
  }
  std::ostringstream text;
  text << "# Camera list with one line of data per camera:\n"
       << "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n"
       << "# Number of cameras: " << cameras.size() << "\n";
  for (const ColmapCamera& camera : cameras) {
    text << camera.camera_id << ' ' << camera.model << ' ' << camera.width_px << ' '
         << camera.height_px;
    for (const double param : camera.params) text << ' ' << FormatDouble(param);
    text << '\n';
  }
  output << text.str();
  if (!output) throw std::runtime_error("writing COLMAP cameras.txt failed");
}

CameraIntrinsics IntrinsicsFromColmap(const ColmapCamera& camera) {
  const ColmapModel* model = FindModel(camera.model);
  if (model == nullptr) {
    throw std::runtime_error(CameraLabel(camera) + ": unknown camera model");
  }
  if (!model->maps_onto_project_model) {
    throw std::runtime_error(CameraLabel(camera) +
                             ": this model does not map onto the pinhole + Brown-Conrady model "
                             "(supported: " +
                             ModelNames(true) + "); undistort the images or recalibrate");
  }
  if (static_cast<int>(camera.params.size()) != model->num_params) {
    throw std::runtime_error(CameraLabel(camera) + ": " + std::to_string(model->num_params) +
                             " parameters (" + std::string(model->params_info) +
                             ") expected, got " + std::to_string(camera.params.size()));
  }
  const std::vector<double>& p = camera.params;
  CameraIntrinsics intrinsics;
  intrinsics.width_px = camera.width_px;
  intrinsics.height_px = camera.height_px;
  double cx_colmap = 0.0;
  double cy_colmap = 0.0;
  if (camera.model == "SIMPLE_PINHOLE" || camera.model == "SIMPLE_RADIAL" ||
      camera.model == "RADIAL") {
    intrinsics.fx_px = p[0];
    intrinsics.fy_px = p[0];
    cx_colmap = p[1];
    cy_colmap = p[2];
    if (camera.model != "SIMPLE_PINHOLE") intrinsics.k1 = p[3];
    if (camera.model == "RADIAL") intrinsics.k2 = p[4];
  } else {  // PINHOLE, OPENCV, FULL_OPENCV: fx, fy, cx, cy, ...
    intrinsics.fx_px = p[0];
    intrinsics.fy_px = p[1];
    cx_colmap = p[2];
    cy_colmap = p[3];
    if (camera.model != "PINHOLE") {
      intrinsics.k1 = p[4];
      intrinsics.k2 = p[5];
      intrinsics.p1 = p[6];
      intrinsics.p2 = p[7];
    }
    if (camera.model == "FULL_OPENCV") {
      intrinsics.k3 = p[8];
      if (p[9] != 0.0 || p[10] != 0.0 || p[11] != 0.0) {
        throw std::runtime_error(
            CameraLabel(camera) + ": rational distortion k4 = " + FormatDouble(p[9]) +
            ", k5 = " + FormatDouble(p[10]) + ", k6 = " + FormatDouble(p[11]) +
            " does not map onto the pinhole + Brown-Conrady model (k4 = k5 = k6 = 0 is required)");
      }
    }
  }
  intrinsics.cx_px = cx_colmap - kColmapPixelOffsetPx;
  intrinsics.cy_px = cy_colmap - kColmapPixelOffsetPx;
  try {
    ValidateIntrinsics(intrinsics);
  } catch (const std::invalid_argument& error) {
    throw std::runtime_error(CameraLabel(camera) + ": " + error.what());
  }
  return intrinsics;
}

ColmapCamera ColmapFromIntrinsics(const CameraIntrinsics& intrinsics, uint32_t camera_id) {
  ValidateIntrinsics(intrinsics);
  ColmapCamera camera;
  camera.camera_id = camera_id;
  camera.width_px = intrinsics.width_px;
  camera.height_px = intrinsics.height_px;
  const double cx_colmap = intrinsics.cx_px + kColmapPixelOffsetPx;
  const double cy_colmap = intrinsics.cy_px + kColmapPixelOffsetPx;
  const bool one_focal = intrinsics.fx_px == intrinsics.fy_px;
  const bool tangential = intrinsics.p1 != 0.0 || intrinsics.p2 != 0.0;
  const bool radial = intrinsics.k1 != 0.0 || intrinsics.k2 != 0.0;
  if (intrinsics.k3 != 0.0) {
    camera.model = "FULL_OPENCV";
    camera.params = {
        intrinsics.fx_px, intrinsics.fy_px, cx_colmap,     cy_colmap, intrinsics.k1, intrinsics.k2,
        intrinsics.p1,    intrinsics.p2,    intrinsics.k3, 0.0,       0.0,           0.0};
  } else if (tangential || (radial && !one_focal)) {
    camera.model = "OPENCV";
    camera.params = {intrinsics.fx_px, intrinsics.fy_px, cx_colmap,     cy_colmap,
                     intrinsics.k1,    intrinsics.k2,    intrinsics.p1, intrinsics.p2};
  } else if (intrinsics.k2 != 0.0) {
    camera.model = "RADIAL";
    camera.params = {intrinsics.fx_px, cx_colmap, cy_colmap, intrinsics.k1, intrinsics.k2};
  } else if (intrinsics.k1 != 0.0) {
    camera.model = "SIMPLE_RADIAL";
    camera.params = {intrinsics.fx_px, cx_colmap, cy_colmap, intrinsics.k1};
  } else if (one_focal) {
    camera.model = "SIMPLE_PINHOLE";
    camera.params = {intrinsics.fx_px, cx_colmap, cy_colmap};
  } else {
    camera.model = "PINHOLE";
    camera.params = {intrinsics.fx_px, intrinsics.fy_px, cx_colmap, cy_colmap};
  }
  return camera;
}

}  // namespace boresight
