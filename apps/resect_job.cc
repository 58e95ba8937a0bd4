#include "apps/resect_job.h"

#include <cctype>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "apps/yaml_fields.h"
#include "io/input_error.h"

namespace boresight::apps {
namespace {

void BindResection(YamlFields& f, ResectionOptions* o) {
  f.Int("min_points", &o->min_points);
  f.Double("default_sigma_px", &o->default_sigma_px);
  f.Double("ransac_threshold_px", &o->ransac_threshold_px);
  f.Double("ransac_confidence", &o->ransac_confidence);
  f.Int("ransac_max_iterations", &o->ransac_max_iterations);
  f.String("robust_loss", &o->robust_loss);
  f.Double("robust_loss_scale_sigma", &o->robust_loss_scale_sigma);
  f.Double("outlier_alpha", &o->outlier_alpha);
  f.Int("max_rejections", &o->max_rejections);
  f.Double("min_spread_ratio", &o->min_spread_ratio);
  f.Bool("use_control_point_sigma", &o->use_control_point_sigma);
  f.Int("max_solver_iterations", &o->max_solver_iterations);
}

void BindBundle(YamlFields& f, BundleAdjustmentOptions* o) {
  f.StringList("self_calibrate", &o->self_calibrate);
  f.String("control_point_mode", &o->control_point_mode);
  f.StringList("fixed_points", &o->fixed_points);
  f.StringList("free_points", &o->free_points);
  f.Double("default_control_point_sigma_m", &o->default_control_point_sigma_m);
  f.Double("default_sigma_px", &o->default_sigma_px);
  f.String("robust_loss", &o->robust_loss);
  f.Double("robust_loss_scale_sigma", &o->robust_loss_scale_sigma);
  f.Double("outlier_threshold_sigma", &o->outlier_threshold_sigma);
  f.Int("max_outlier_rounds", &o->max_outlier_rounds);
  f.Int("max_iterations", &o->max_iterations);
  f.Bool("compute_covariance", &o->compute_covariance);
}

// 1-based line of `key` in `mapping`, 0 when it is not there.
int KeyLine(const YAML::Node& mapping, const std::string& key) {
  if (!mapping.IsMap()) return 0;
  for (const auto& entry : mapping) {
    if (entry.first.Scalar() == key) return entry.first.Mark().line + 1;
  }
  return 0;
}

// Runs `check` (an options struct's Check(), whose messages read "<prefix><field> ...") and turns
// its std::invalid_argument into an InputError at the line of that field in `mapping`.
template <typename Check>
void CheckAt(Check check, const std::string& source, const YAML::Node& mapping,
             const std::string& section, const std::string& prefix) {
  try {
    check();
  } catch (const std::invalid_argument& e) {
    std::string reason = e.what();
    if (reason.rfind(prefix, 0) == 0) reason = reason.substr(prefix.size());
    size_t end = 0;
    while (end < reason.size() &&
           (std::isalnum(static_cast<unsigned char>(reason[end])) != 0 || reason[end] == '_')) {
      ++end;
    }
    const std::string field = reason.substr(0, end);
    const int line = KeyLine(mapping, field);
    if (line == 0) throw InputError(source, mapping.Mark().line + 1, section, reason);
    std::string rest = reason.substr(end);
    if (rest.rfind(": ", 0) == 0) rest = rest.substr(2);
    if (!rest.empty() && rest[0] == ' ') rest = rest.substr(1);
    throw InputError(source, line, section.empty() ? field : section + "." + field, rest);
  }
}

}  // namespace

void ResectJob::Check() const {
  if (control.empty()) throw std::invalid_argument("control: no control_points.csv given");
  if (observations.empty()) throw std::invalid_argument("observations: no observations.csv given");
  if (camera.empty()) throw std::invalid_argument("camera: no camera.yaml given");
  if (out.empty()) throw std::invalid_argument("out: no output folder given");
  if (world_frame != "local_enu" && world_frame != "utm" && world_frame != "geodetic" &&
      world_frame != "target") {
    throw std::invalid_argument("world_frame: '" + world_frame +
                                "' is not one of local_enu, utm, geodetic, target");
  }
  if (world_frame == "geodetic") {
    throw std::invalid_argument(
        "world_frame: geodetic control points (degrees) cannot be used directly; convert them to "
        "local_enu or utm metres first");
  }
  if (!bundle_adjustment && !bundle.self_calibrate.empty()) {
    throw std::invalid_argument(
        "bundle.self_calibrate: self-calibration needs the bundle adjustment "
        "(bundle_adjustment: true, no --no-bundle-adjustment)");
  }
  if (num_threads < 1) throw std::invalid_argument("num_threads: must be at least 1");
  resection.Check();
  bundle.Check();
}

void ApplyResectConfig(const std::filesystem::path& path, ResectJob* job) {
  const std::string source = path.string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(source);
  } catch (const YAML::BadFile&) {
    throw InputError(source, 0, "", "cannot open the file");
  } catch (const YAML::Exception& e) {
    throw InputError(source, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
  const std::filesystem::path folder = path.parent_path();
  const auto relative = [&](std::string* p) {
    if (!p->empty() && std::filesystem::path(*p).is_relative()) *p = (folder / *p).string();
  };
  ResectJob loaded = *job;
  loaded.control.clear();
  loaded.observations.clear();
  loaded.camera.clear();
  loaded.out.clear();
  YamlFields fields(source, "");
  fields.String("control", &loaded.control);
  fields.String("observations", &loaded.observations);
  fields.String("camera", &loaded.camera);
  fields.String("out", &loaded.out);
  fields.String("world_frame", &loaded.world_frame);
  fields.Bool("bundle_adjustment", &loaded.bundle_adjustment);
  fields.Bool("allow_tie_points", &loaded.allow_tie_points);
  fields.Int("num_threads", &loaded.num_threads);
  fields.Mapping("resection", [&](const YAML::Node& node, const std::string& prefix) {
    YamlFields nested(source, prefix);
    BindResection(nested, &loaded.resection);
    nested.Apply(node);
  });
  fields.Mapping("bundle", [&](const YAML::Node& node, const std::string& prefix) {
    YamlFields nested(source, prefix);
    BindBundle(nested, &loaded.bundle);
    nested.Apply(node);
  });
  fields.Apply(root);
  const YAML::Node& const_root = root;
  if (const_root["resection"]) {
    CheckAt([&] { loaded.resection.Check(); }, source, const_root["resection"], "resection",
            "resection options: ");
  }
  if (const_root["bundle"]) {
    CheckAt([&] { loaded.bundle.Check(); }, source, const_root["bundle"], "bundle",
            "bundle adjustment options: ");
  }
  for (std::string* p : {&loaded.control, &loaded.observations, &loaded.camera, &loaded.out}) {
    relative(p);
  }
  // Paths not in the file keep what the job had.
  if (loaded.control.empty()) loaded.control = job->control;
  if (loaded.observations.empty()) loaded.observations = job->observations;
  if (loaded.camera.empty()) loaded.camera = job->camera;
  if (loaded.out.empty()) loaded.out = job->out;
  *job = loaded;
}

}  // namespace boresight::apps
