// The resect configuration file: keys equal field names, unknown keys and bad values are errors
// naming the file, line and key, relative paths are relative to the file.
#include "apps/resect_job.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "io/input_error.h"

namespace boresight::apps {
namespace {

namespace fs = std::filesystem;

fs::path WriteConfig(const std::string& name, const std::string& text) {
  const fs::path folder = fs::temp_directory_path() / "boresight_resect_job_test";
  fs::create_directories(folder);
  const fs::path path = folder / name;
  std::ofstream(path) << text;
  return path;
}

// Applies the file and returns the InputError's what(), or "" when none was thrown.
std::string ErrorOf(const fs::path& path) {
  ResectJob job;
  try {
    ApplyResectConfig(path, &job);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ResectJobTest, EveryKeyReachesItsField) {
  const fs::path path = WriteConfig("full.yaml", R"(control: cp.csv
observations: /abs/obs.csv
camera: cam.yaml
out: result
world_frame: utm
bundle_adjustment: true
allow_tie_points: false
num_threads: 2
resection:
  min_points: 8
  default_sigma_px: 0.7
  ransac_threshold_px: 5
  ransac_confidence: 0.99
  ransac_max_iterations: 100
  robust_loss: cauchy
  robust_loss_scale_sigma: 3
  outlier_alpha: 0.01
  max_rejections: 4
  min_spread_ratio: 0.01
  use_control_point_sigma: false
  max_solver_iterations: 50
bundle:
  self_calibrate: [f, k1]
  control_point_mode: fixed
  fixed_points: [A]
  free_points: B, C
  default_control_point_sigma_m: 0.02
  default_sigma_px: 0.9
  robust_loss: none
  robust_loss_scale_sigma: 1.5
  outlier_threshold_sigma: 5
  max_outlier_rounds: 2
  max_iterations: 20
  compute_covariance: false
)");
  ResectJob job;
  ApplyResectConfig(path, &job);
  EXPECT_EQ(fs::path(job.control), path.parent_path() / "cp.csv");
  EXPECT_EQ(job.observations, "/abs/obs.csv");
  EXPECT_EQ(fs::path(job.out), path.parent_path() / "result");
  EXPECT_EQ(job.world_frame, "utm");
  EXPECT_FALSE(job.allow_tie_points);
  EXPECT_EQ(job.num_threads, 2);
  EXPECT_EQ(job.resection.min_points, 8);
  EXPECT_DOUBLE_EQ(job.resection.default_sigma_px, 0.7);
  EXPECT_EQ(job.resection.robust_loss, "cauchy");
  EXPECT_DOUBLE_EQ(job.resection.outlier_alpha, 0.01);
  EXPECT_EQ(job.resection.max_rejections, 4);
  EXPECT_FALSE(job.resection.use_control_point_sigma);
  EXPECT_EQ(job.bundle.self_calibrate, (std::vector<std::string>{"f", "k1"}));
  EXPECT_EQ(job.bundle.control_point_mode, "fixed");
  EXPECT_EQ(job.bundle.free_points, (std::vector<std::string>{"B", "C"}));
  EXPECT_DOUBLE_EQ(job.bundle.default_control_point_sigma_m, 0.02);
  EXPECT_EQ(job.bundle.max_outlier_rounds, 2);
  EXPECT_FALSE(job.bundle.compute_covariance);
  EXPECT_NO_THROW(job.Check());
}

TEST(ResectJobTest, UnknownKeysNameFileLineAndKey) {
  const std::string error =
      ErrorOf(WriteConfig("unknown.yaml", "control: a\nbundle:\n  selfcal: [f]\n"));
  EXPECT_NE(error.find("unknown.yaml:3: bundle.selfcal: unknown key"), std::string::npos) << error;
}

TEST(ResectJobTest, WrongTypesNameFileLineAndKey) {
  EXPECT_NE(ErrorOf(WriteConfig("type.yaml", "resection:\n  min_points: many\n"))
                .find("type.yaml:2: resection.min_points:"),
            std::string::npos);
  EXPECT_NE(ErrorOf(WriteConfig("bool.yaml", "bundle_adjustment: yes please\n"))
                .find("bool.yaml:1: bundle_adjustment: expected true or false"),
            std::string::npos);
}

TEST(ResectJobTest, OutOfRangeValuesNameTheLineOfTheField) {
  const std::string error = ErrorOf(
      WriteConfig("range.yaml", "out: x\nresection:\n  min_points: 6\n  outlier_alpha: 2\n"));
  EXPECT_NE(error.find("range.yaml:4: resection.outlier_alpha: must be in (0, 0.5)"),
            std::string::npos)
      << error;
  const std::string term =
      ErrorOf(WriteConfig("term.yaml", "bundle:\n  self_calibrate: [f, k9]\n"));
  EXPECT_NE(term.find("term.yaml:2: bundle.self_calibrate: 'k9'"), std::string::npos) << term;
}

TEST(ResectJobTest, SyntaxErrorsAndMissingFilesAreReported) {
  EXPECT_NE(ErrorOf(WriteConfig("syntax.yaml", "control: [a\n")).find("syntax.yaml:"),
            std::string::npos);
  EXPECT_NE(ErrorOf("/nonexistent/x.yaml").find("cannot open"), std::string::npos);
}

TEST(ResectJobTest, CheckRefusesGeodeticWorldAndSelfCalibrationWithoutBundle) {
  ResectJob job;
  job.control = "a";
  job.observations = "b";
  job.camera = "c";
  job.out = "d";
  EXPECT_NO_THROW(job.Check());
  job.world_frame = "geodetic";
  EXPECT_THROW(job.Check(), std::invalid_argument);
  job.world_frame = "local_enu";
  job.bundle_adjustment = false;
  job.bundle.self_calibrate = {"f"};
  EXPECT_THROW(job.Check(), std::invalid_argument);
  job.out.clear();
  job.bundle.self_calibrate.clear();
  EXPECT_THROW(job.Check(), std::invalid_argument);
}

}  // namespace
}  // namespace boresight::apps
