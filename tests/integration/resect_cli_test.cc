// End-to-end: the `boresight` binary on the example campaign of datasets/facade_example, compared
// with its truth, and on broken inputs, which must fail with a message naming file and line.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "calib/geometry/angles.h"
#include "calib/geometry/rotation.h"
#include "io/csv_table.h"
#include "run_boresight.h"

namespace boresight {
namespace {

namespace fs = std::filesystem;
using testing::RunBoresight;

const fs::path kDataset = fs::path(BORESIGHT_SOURCE_DIR) / "datasets" / "facade_example";

fs::path FreshFolder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("boresight_it_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string Slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ResectCliTest, OrientsTheExampleCampaignWithinItsSigmas) {
  const fs::path out = FreshFolder("example");
  const testing::CommandResult run = RunBoresight(
      "resect --config " + (kDataset / "resect.yaml").string() + " --out " + out.string(), out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("24 of 24 images oriented"), std::string::npos) << run.output;

  // Truth from the dataset, estimates from the command's poses.json.
  std::ifstream truth_file(kDataset / "truth_poses.csv");
  const CsvTable truth = CsvTable::Parse(truth_file, "truth_poses.csv");
  std::map<std::string, Eigen::Vector3d> true_centres;
  std::map<std::string, Eigen::Quaterniond> true_rotations;
  for (int row = 0; row < truth.num_rows(); ++row) {
    const auto col = [&](const char* name) { return truth.Number(row, truth.RequireColumn(name)); };
    const std::string name = truth.Text(row, truth.RequireColumn("image"));
    true_centres[name] = {col("cam_in_world_x_m"), col("cam_in_world_y_m"),
                          col("cam_in_world_z_m")};
    true_rotations[name] = Eigen::Quaterniond(col("quaternion_w"), col("quaternion_x"),
                                              col("quaternion_y"), col("quaternion_z"));
  }
  const nlohmann::json poses = nlohmann::json::parse(Slurp(out / "poses.json"));
  EXPECT_EQ(poses["conventions"]["world_frame"], "local_enu");
  EXPECT_TRUE(poses["adjustment"]["bundle_adjusted"].get<bool>());
  ASSERT_EQ(poses["images"].size(), 24u);
  for (const auto& image : poses["images"]) {
    const std::string name = image["name"];
    ASSERT_EQ(image["status"], "ok") << name;
    const auto& c = image["world_from_cam"]["cam_in_world_m"];
    const auto& s = image["sigma"]["cam_in_world_m"];
    const auto& q = image["world_from_cam"]["quaternion_wxyz"];
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_LT(std::abs(c[axis].get<double>() - true_centres.at(name)[axis]),
                4.5 * s[axis].get<double>())
          << name << " axis " << axis;
    }
    const Eigen::Quaterniond rotation(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(),
                                      q[3].get<double>());
    EXPECT_LT(DegFromRad(GeodesicAngleRad(rotation, true_rotations.at(name))), 0.1) << name;
  }

  // Exactly the three simulated blunders are rejected.
  std::ifstream blunder_file(kDataset / "truth_blunders.csv");
  const CsvTable blunders = CsvTable::Parse(blunder_file, "truth_blunders.csv");
  std::set<std::pair<std::string, std::string>> expected;
  for (int row = 0; row < blunders.num_rows(); ++row) {
    expected.insert({blunders.Text(row, blunders.RequireColumn("image")),
                     blunders.Text(row, blunders.RequireColumn("point_id"))});
  }
  std::ifstream residual_file(out / "residuals.csv");
  const CsvTable residuals = CsvTable::Parse(residual_file, "residuals.csv");
  std::set<std::pair<std::string, std::string>> rejected;
  for (int row = 0; row < residuals.num_rows(); ++row) {
    if (residuals.Text(row, residuals.RequireColumn("rejected")) == "1") {
      rejected.insert({residuals.Text(row, residuals.RequireColumn("image")),
                       residuals.Text(row, residuals.RequireColumn("point_id"))});
    }
  }
  EXPECT_EQ(rejected, expected);
  EXPECT_TRUE(fs::exists(out / "poses.csv"));
  EXPECT_TRUE(fs::exists(out / "camera.yaml"));
}

TEST(ResectCliTest, SelfCalibrationWritesTheAdjustedCameraWithSigmas) {
  const fs::path out = FreshFolder("selfcal");
  const testing::CommandResult run =
      RunBoresight("resect --config " + (kDataset / "resect.yaml").string() +
                       " --self-calibrate f,cx,cy,k1,k2 --out " + out.string(),
                   out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string camera = Slurp(out / "camera.yaml");
  EXPECT_NE(camera.find("# sigma"), std::string::npos) << camera;
  const nlohmann::json poses = nlohmann::json::parse(Slurp(out / "poses.json"));
  int estimated = 0;
  for (const auto& term : poses["camera"]["terms"]) estimated += term["estimated"].get<bool>();
  EXPECT_EQ(estimated, 5);
  EXPECT_EQ(poses["camera"]["correlation"].size(), 5u);
}

TEST(ResectCliTest, BrokenObservationFileNamesTheFileAndLine) {
  const fs::path out = FreshFolder("broken");
  fs::copy(kDataset, out / "campaign");
  const fs::path observations = out / "campaign" / "observations.csv";
  std::string text = Slurp(observations);
  const size_t third_row = text.find("IMG_0001.JPG,CP006,");
  ASSERT_NE(third_row, std::string::npos);
  const size_t start = third_row + std::string("IMG_0001.JPG,CP006,").size();
  text.replace(start, text.find(',', start) - start, "abc");
  std::ofstream(observations) << text;
  const testing::CommandResult run =
      RunBoresight("resect --config " + (out / "campaign" / "resect.yaml").string() + " --out " +
                       (out / "result").string(),
                   out);
  EXPECT_EQ(run.exit_code, 3) << run.output;
  EXPECT_NE(run.output.find("observations.csv:5: column u_px"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out / "result" / "poses.csv"));
}

TEST(ResectCliTest, UnknownConfigKeyIsAnError) {
  const fs::path out = FreshFolder("badkey");
  std::ofstream(out / "bad.yaml") << "control: a.csv\nresection:\n  min_point: 5\n";
  const testing::CommandResult run =
      RunBoresight("resect --config " + (out / "bad.yaml").string(), out);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("bad.yaml:3: resection.min_point: unknown key"), std::string::npos)
      << run.output;
}

TEST(ResectCliTest, ImagesWithTooFewPointsFailWhileTheOthersAreSolved) {
  const fs::path out = FreshFolder("fewpoints");
  fs::copy(kDataset, out / "campaign");
  // Keep only 4 observations of IMG_0001.JPG.
  std::istringstream lines(Slurp(out / "campaign" / "observations.csv"));
  std::ostringstream kept;
  std::string line;
  int img1 = 0;
  while (std::getline(lines, line)) {
    if (line.rfind("IMG_0001.JPG,", 0) == 0 && ++img1 > 4) continue;
    kept << line << "\n";
  }
  std::ofstream(out / "campaign" / "observations.csv") << kept.str();
  const testing::CommandResult run =
      RunBoresight("resect --config " + (out / "campaign" / "resect.yaml").string() + " --out " +
                       (out / "result").string(),
                   out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("23 of 24 images oriented (1 failed"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("too_few_points"), std::string::npos) << run.output;
  const std::string csv = Slurp(out / "result" / "poses.csv");
  EXPECT_NE(csv.find("IMG_0001.JPG,too_few_points"), std::string::npos);
}

TEST(ResectCliTest, UnknownCommandAndHelp) {
  const fs::path out = FreshFolder("help");
  EXPECT_EQ(RunBoresight("frobnicate", out).exit_code, 2);
  const testing::CommandResult help = RunBoresight("--help", out);
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("resect"), std::string::npos);
}

}  // namespace
}  // namespace boresight
