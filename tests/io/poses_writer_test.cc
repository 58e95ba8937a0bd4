// poses.csv / poses.json / points.csv / residuals.csv: the one place that writes quaternions w
// first, proven with a known rotation, and the columns that readers of these files rely on.
#include "io/poses_writer.h"

#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "calib/geometry/angles.h"
#include "calib/geometry/rotation.h"
#include "io/csv_table.h"

namespace boresight {
namespace {

PoseRecord KnownPose() {
  // 90 deg about world x: q = (w, x, y, z) = (cos 45, sin 45, 0, 0).
  PoseRecord p;
  p.image_name = "IMG_0001.JPG";
  p.status = "ok";
  p.source = "resection";
  p.world_from_cam =
      Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX())),
              Eigen::Vector3d(1.5, -12.0, 1.6));
  p.sigma_cam_in_world_m = Eigen::Vector3d(0.01, 0.02, 0.03);
  p.sigma_omega_phi_kappa_rad = Eigen::Vector3d(RadFromDeg(0.1), RadFromDeg(0.2), RadFromDeg(0.3));
  p.points_used = 20;
  p.points_rejected = 1;
  p.rms_reprojection_px = 0.4;
  return p;
}

TEST(PosesWriterTest, CsvWritesTheQuaternionWFirstAndOmegaPhiKappaInDegrees) {
  PoseRecord failed;
  failed.image_name = "IMG_0002.JPG";
  failed.status = "too_few_points";
  failed.source = "resection";
  std::ostringstream out;
  WritePosesCsv(out, {KnownPose(), failed});
  std::istringstream in(out.str());
  const CsvTable table = CsvTable::Parse(in, "poses.csv");
  ASSERT_EQ(table.num_rows(), 2);
  const auto number = [&](int row, const char* column) {
    return table.Number(row, table.RequireColumn(column));
  };
  EXPECT_NEAR(number(0, "quaternion_w"), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(number(0, "quaternion_x"), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(number(0, "quaternion_y"), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(number(0, "cam_in_world_y_m"), -12.0);
  // world_from_cam_photo = Rx(90) * diag(1, -1, -1) = Rx(-90): omega = -90, phi = kappa = 0.
  EXPECT_NEAR(number(0, "omega_deg"), -90.0, 1e-9);
  EXPECT_NEAR(number(0, "phi_deg"), 0.0, 1e-9);
  EXPECT_NEAR(number(0, "kappa_deg"), 0.0, 1e-9);
  EXPECT_NEAR(number(0, "sigma_kappa_deg"), 0.3, 1e-12);
  EXPECT_EQ(table.Text(1, table.RequireColumn("status")), "too_few_points");
  EXPECT_EQ(table.Text(1, table.RequireColumn("quaternion_w")), "");  // no pose, no number
}

TEST(PosesWriterTest, JsonHasConventionsAndWFirstQuaternion) {
  ResectReport report;
  report.software_version = "test";
  report.world_frame = "local_enu";
  report.poses = {KnownPose()};
  ObservationResidual rejected;
  rejected.image_name = "IMG_0001.JPG";
  rejected.point_id = "CP7";
  rejected.rejected = true;
  rejected.reason = "normalised residual 9 > 3.7";
  rejected.source_line = 12;
  report.residuals = {rejected};
  std::ostringstream out;
  WritePosesJson(out, report);
  const nlohmann::json json = nlohmann::json::parse(out.str());
  EXPECT_EQ(json["conventions"]["world_frame"], "local_enu");
  EXPECT_TRUE(json["conventions"].contains("omega_phi_kappa"));
  const auto& q = json["images"][0]["world_from_cam"]["quaternion_wxyz"];
  EXPECT_NEAR(q[0].get<double>(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(q[1].get<double>(), std::sqrt(0.5), 1e-15);
  EXPECT_EQ(json["images"][0]["rejected_observations"][0]["point_id"], "CP7");
  EXPECT_EQ(json["images"][0]["rejected_observations"][0]["line"], 12);
}

TEST(PosesWriterTest, PointsCsvLeavesTheSurveyDifferenceEmptyForTiePoints) {
  PointRecord check{"CP1", "free", {1, 2, 3}, {0.01, 0.01, 0.02}, {0.004, -0.002, 0.001}, 5};
  PointRecord tie{"T1", "tie", {4, 5, 6}, {0.02, 0.02, 0.03}, {0, 0, 0}, 3};
  std::ostringstream out;
  WritePointsCsv(out, {check, tie});
  std::istringstream in(out.str());
  const CsvTable table = CsvTable::Parse(in, "points.csv");
  ASSERT_EQ(table.num_rows(), 2);
  EXPECT_DOUBLE_EQ(table.Number(0, table.RequireColumn("difference_x_m")), 0.004);
  EXPECT_EQ(table.Text(1, table.RequireColumn("difference_x_m")), "");
  EXPECT_EQ(table.Text(1, table.RequireColumn("role")), "tie");
}

TEST(PosesWriterTest, ResidualsCsvListsRejectionsWithReasons) {
  ObservationResidual r;
  r.image_name = "IMG_0001.JPG";
  r.point_id = "CP7";
  r.source_line = 12;
  r.residual_px = Eigen::Vector2d(25.0, -3.0);
  r.rejected = true;
  r.reason = "normalised residual 9 > 3.7";
  std::ostringstream out;
  WriteResidualsCsv(out, {r});
  std::istringstream in(out.str());
  const CsvTable table = CsvTable::Parse(in, "residuals.csv");
  EXPECT_EQ(table.Text(0, table.RequireColumn("rejected")), "1");
  EXPECT_EQ(table.Text(0, table.RequireColumn("reason")), "normalised residual 9 > 3.7");
  EXPECT_DOUBLE_EQ(table.Number(0, table.RequireColumn("residual_u_px")), 25.0);
}

}  // namespace
}  // namespace boresight
