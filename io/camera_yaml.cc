#include "io/camera_yaml.h"

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "io/input_error.h"
#include "io/input_file.h"
#include "io/number_text.h"

namespace boresight {
namespace {

// A key of the file and the member it sets.
struct DoubleKey {
  std::string_view name;
  double CameraIntrinsics::*member;
  bool required;
  bool positive;
};

constexpr std::array<DoubleKey, 9> kDoubleKeys = {{
    {"fx_px", &CameraIntrinsics::fx_px, true, true},
    {"fy_px", &CameraIntrinsics::fy_px, true, true},
    {"cx_px", &CameraIntrinsics::cx_px, true, false},
    {"cy_px", &CameraIntrinsics::cy_px, true, false},
    {"k1", &CameraIntrinsics::k1, false, false},
    {"k2", &CameraIntrinsics::k2, false, false},
    {"p1", &CameraIntrinsics::p1, false, false},
    {"p2", &CameraIntrinsics::p2, false, false},
    {"k3", &CameraIntrinsics::k3, false, false},
}};

constexpr std::string_view kModel = "opencv";
constexpr std::string_view kKnownKeys =
    "model, width_px, height_px, fx_px, fy_px, cx_px, cy_px, k1, k2, p1, p2, k3";

int LineOf(const YAML::Node& node) { return node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }

bool IsKnownKey(std::string_view key) {
  if (key == "model" || key == "width_px" || key == "height_px") return true;
  for (const DoubleKey& double_key : kDoubleKeys) {
    if (double_key.name == key) return true;
  }
  return false;
}

std::string Quoted(std::string_view text) {
  std::string quoted(1, '\'');
  quoted += text;
  quoted += '\'';
  return quoted;
}

// A value of the mapping, with the line of its key.
struct Entry {
  std::string text;
  int line = 0;
};

// The keys of the root mapping with their scalar values, checked for unknown, duplicate and
// non-scalar entries.
std::map<std::string, Entry> ReadEntries(const YAML::Node& root, const std::string& source) {
  std::map<std::string, Entry> entries;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const YAML::Node key_node = it->first;  // copies: `it->` yields a temporary
    const YAML::Node value_node = it->second;
    const int line = LineOf(key_node);
    if (!key_node.IsScalar()) {
      throw InputError(source, line, "",
                       "a key must be a plain name (known keys: " + std::string(kKnownKeys) + ")");
    }
    const std::string& key = key_node.Scalar();
    if (!IsKnownKey(key)) {
      throw InputError(source, line, key,
                       "unknown key (known keys: " + std::string(kKnownKeys) + ")");
    }
    if (const auto first = entries.find(key); first != entries.end()) {
      throw InputError(source, line, key,
                       "duplicate key (first on line " + std::to_string(first->second.line) + ")");
    }
    if (value_node.IsNull()) throw InputError(source, line, key, "has no value");
    if (!value_node.IsScalar()) {
      throw InputError(source, line, key, "expected a single value, not a list or a mapping");
    }
    entries.emplace(key, Entry{value_node.Scalar(), line});
  }
  return entries;
}

}  // namespace

CameraIntrinsics ReadCameraYaml(std::istream& in, const std::string& source_name) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(in);
  } catch (const YAML::Exception& error) {
    throw InputError(source_name, error.mark.line >= 0 ? error.mark.line + 1 : 0, "",
                     "YAML syntax error: " + error.msg);
  }
  if (documents.empty() || (documents.size() == 1 && documents.front().IsNull())) {
    throw InputError(source_name, 0, "",
                     "file is empty: expected the keys " + std::string(kKnownKeys));
  }
  if (documents.size() > 1) {
    throw InputError(source_name, LineOf(documents[1]), "",
                     "holds " + std::to_string(documents.size()) + " YAML documents, expected one");
  }
  const YAML::Node& root = documents.front();
  if (!root.IsMap()) {
    throw InputError(source_name, LineOf(root), "",
                     "expected a mapping of keys (model: opencv, width_px: ..., ...)");
  }
  const std::map<std::string, Entry> entries = ReadEntries(root, source_name);

  const auto require = [&](std::string_view key) -> const Entry& {
    const auto it = entries.find(std::string(key));
    if (it == entries.end())
      throw InputError(source_name, 0, std::string(key), "missing required key");
    return it->second;
  };
  const Entry& model = require("model");
  if (model.text != kModel) {
    throw InputError(
        source_name, model.line, "model",
        Quoted(model.text) + " is not supported (expected '" + std::string(kModel) + "')");
  }

  CameraIntrinsics camera;
  for (const auto& [key, member] : {std::pair{"width_px", &CameraIntrinsics::width_px},
                                    std::pair{"height_px", &CameraIntrinsics::height_px}}) {
    const Entry& entry = require(key);
    std::string reason;
    if (!ParseInt(entry.text, &(camera.*member), &reason)) {
      throw InputError(source_name, entry.line, key, reason);
    }
    if (camera.*member <= 0) {
      throw InputError(source_name, entry.line, key, "must be positive, got " + entry.text);
    }
  }
  for (const DoubleKey& double_key : kDoubleKeys) {
    const std::string key(double_key.name);
    const auto it = entries.find(key);
    if (it == entries.end()) {
      if (double_key.required) require(key);
      continue;
    }
    const Entry& entry = it->second;
    std::string reason;
    if (!ParseFiniteDouble(entry.text, &(camera.*double_key.member), &reason)) {
      throw InputError(source_name, entry.line, key, reason);
    }
    if (double_key.positive && !(camera.*double_key.member > 0.0)) {
      throw InputError(source_name, entry.line, key, "must be positive, got " + entry.text);
    }
  }
  return camera;
}

CameraIntrinsics ReadCameraYaml(const std::filesystem::path& path) {
  std::ifstream in = OpenInputFile(path);
  return ReadCameraYaml(in, path.string());
}

void WriteCameraYaml(std::ostream& out, const CameraIntrinsics& camera,
                     const CameraYamlWriteOptions& options) {
  if (camera.width_px <= 0 || camera.height_px <= 0) {
    throw std::invalid_argument("WriteCameraYaml: image size " + std::to_string(camera.width_px) +
                                " x " + std::to_string(camera.height_px) + " px is not positive");
  }
  for (const DoubleKey& double_key : kDoubleKeys) {
    const double value = camera.*double_key.member;
    const std::string key(double_key.name);
    if (!std::isfinite(value))
      throw std::invalid_argument("WriteCameraYaml: " + key + " is not finite");
    if (double_key.positive && !(value > 0.0)) {
      throw std::invalid_argument("WriteCameraYaml: " + key + " must be positive, got " +
                                  FormatDouble(value));
    }
  }
  for (const auto& [key, sigma] : options.sigma_by_key) {
    bool known = false;
    for (const DoubleKey& double_key : kDoubleKeys) known = known || double_key.name == key;
    if (!known) throw std::invalid_argument("WriteCameraYaml: sigma of unknown key " + Quoted(key));
    if (!std::isfinite(sigma) || sigma < 0.0) {
      throw std::invalid_argument("WriteCameraYaml: sigma of " + key + " must be finite and >= 0");
    }
  }

  if (!options.comment.empty()) {
    std::istringstream lines(options.comment);
    for (std::string line; std::getline(lines, line);) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      out << (line.empty() ? "#" : "# " + line) << '\n';
    }
  }
  out << "# Pinhole camera with Brown-Conrady distortion, OpenCV order (k1, k2, p1, p2, k3).\n"
         "# Frame cam: x right, y down, z along the optical axis. Pixels: the centre of the\n"
         "# top-left pixel is (0, 0). fx_px, fy_px, cx_px, cy_px in pixels; k1 ... k3 "
         "dimensionless.\n";
  out << "model: " << kModel << '\n';
  out << "width_px: " << camera.width_px << '\n';
  out << "height_px: " << camera.height_px << '\n';
  for (const DoubleKey& double_key : kDoubleKeys) {
    out << double_key.name << ": " << FormatDouble(camera.*double_key.member);
    const auto sigma = options.sigma_by_key.find(std::string(double_key.name));
    if (sigma != options.sigma_by_key.end()) out << "  # sigma " << FormatDouble(sigma->second);
    out << '\n';
  }
  if (!out) throw std::runtime_error("WriteCameraYaml: writing to the stream failed");
}

}  // namespace boresight
