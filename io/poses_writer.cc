#include "io/poses_writer.h"

#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "calib/geometry/angles.h"
#include "calib/geometry/rotation.h"
#include "io/csv_write.h"
#include "io/number_text.h"

namespace boresight {
namespace {

using Json = nlohmann::ordered_json;

// JSON has no NaN: unknown numbers are written as null.
Json Number(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

Json Vector(const Eigen::Vector3d& v) {
  return Json::array({Number(v.x()), Number(v.y()), Number(v.z())});
}

Eigen::Vector3d OmegaPhiKappaDeg(const Rigid3d& world_from_cam) {
  const OmegaPhiKappa opk = OmegaPhiKappaFromWorldFromCamPhoto(
      world_from_cam.rotation.toRotationMatrix() * CamPhotoFromCam().transpose());
  return {DegFromRad(opk.omega_rad), DegFromRad(opk.phi_rad), DegFromRad(opk.kappa_rad)};
}

Json ConventionsBlock(const std::string& world_frame) {
  Json c;
  c["world_frame"] = world_frame;
  c["transform_naming"] = "a_from_b maps coordinates in b to coordinates in a";
  c["world_from_cam"] = "camera frame cam (OpenCV: x right, y down, z forward) to world";
  c["quaternion"] = "Hamilton, unit, written w first (quaternion_wxyz)";
  c["cam_in_world_m"] = "perspective centre in the world frame, metres";
  c["omega_phi_kappa"] =
      "world_from_cam_photo = Rx(omega) Ry(phi) Rz(kappa), cam_photo = x right, y up, z backwards";
  c["angles_unit"] = "degrees";
  c["pixels"] = "centre of the top-left pixel at (0, 0), u right, v down";
  c["residuals"] = "observed minus projected, pixels";
  c["sigmas"] = "1 sigma at the a-priori scale (sigma0 = 1)";
  c["rotation_error"] = "world_from_cam_true = Exp(error_in_world) * world_from_cam";
  return c;
}

std::string Text(double value) { return std::isfinite(value) ? FormatDouble(value) : ""; }

}  // namespace

void WritePosesCsv(std::ostream& out, const std::vector<PoseRecord>& poses) {
  out << "# boresight poses: world_from_cam (cam = OpenCV camera frame), quaternion w first, "
         "omega/phi/kappa of world_from_cam_photo in degrees, sigmas 1-sigma\n";
  const std::vector<std::string> header = {"image",
                                           "status",
                                           "source",
                                           "quaternion_w",
                                           "quaternion_x",
                                           "quaternion_y",
                                           "quaternion_z",
                                           "cam_in_world_x_m",
                                           "cam_in_world_y_m",
                                           "cam_in_world_z_m",
                                           "omega_deg",
                                           "phi_deg",
                                           "kappa_deg",
                                           "sigma_x_m",
                                           "sigma_y_m",
                                           "sigma_z_m",
                                           "sigma_omega_deg",
                                           "sigma_phi_deg",
                                           "sigma_kappa_deg",
                                           "points_used",
                                           "points_rejected",
                                           "rms_reprojection_px"};
  WriteCsvRecord(out, header);
  for (const PoseRecord& p : poses) {
    std::vector<std::string> row = {p.image_name, p.status, p.source};
    if (p.status == "ok") {
      const Eigen::Quaterniond& q = p.world_from_cam.rotation;
      const Eigen::Vector3d& c = p.world_from_cam.translation;
      const Eigen::Vector3d opk = OmegaPhiKappaDeg(p.world_from_cam);
      for (double v : {q.w(), q.x(), q.y(), q.z(), c.x(), c.y(), c.z(), opk.x(), opk.y(), opk.z(),
                       p.sigma_cam_in_world_m.x(), p.sigma_cam_in_world_m.y(),
                       p.sigma_cam_in_world_m.z(), DegFromRad(p.sigma_omega_phi_kappa_rad.x()),
                       DegFromRad(p.sigma_omega_phi_kappa_rad.y()),
                       DegFromRad(p.sigma_omega_phi_kappa_rad.z())}) {
        row.push_back(Text(v));
      }
    } else {
      row.resize(row.size() + 16);
    }
    row.push_back(std::to_string(p.points_used));
    row.push_back(std::to_string(p.points_rejected));
    row.push_back(p.status == "ok" ? Text(p.rms_reprojection_px) : "");
    WriteCsvRecord(out, row);
  }
  if (!out) throw std::runtime_error("poses.csv: write failed");
}

void WritePosesJson(std::ostream& out, const ResectReport& report) {
  Json root;
  root["software"] = {{"name", "boresight"}, {"version", report.software_version}};
  root["conventions"] = ConventionsBlock(report.world_frame);
  Json inputs = Json::object();
  for (const auto& [role, path] : report.inputs) inputs[role] = path;
  root["inputs"] = inputs;

  const CameraIntrinsics& c = report.camera;
  Json camera = {{"model", "opencv"},
                 {"width_px", c.width_px},
                 {"height_px", c.height_px},
                 {"fx_px", c.fx_px},
                 {"fy_px", c.fy_px},
                 {"cx_px", c.cx_px},
                 {"cy_px", c.cy_px},
                 {"k1", c.k1},
                 {"k2", c.k2},
                 {"p1", c.p1},
                 {"p2", c.p2},
                 {"k3", c.k3}};
  Json terms = Json::array();
  for (const IntrinsicTerm& t : report.intrinsic_terms) {
    terms.push_back({{"name", t.name},
                     {"value", Number(t.value)},
                     {"sigma", Number(t.sigma)},
                     {"estimated", t.estimated}});
  }
  camera["terms"] = terms;
  Json correlation = Json::array();
  for (const auto& row : report.intrinsic_correlation) {
    Json r = Json::array();
    for (double v : row) r.push_back(Number(v));
    correlation.push_back(r);
  }
  camera["correlation"] = correlation;
  root["camera"] = camera;

  Json adjustment;
  adjustment["bundle_adjusted"] = report.bundle_adjusted;
  adjustment["sigma0"] = Number(report.bundle_sigma0);
  adjustment["redundancy"] = report.bundle_redundancy;
  adjustment["message"] = report.bundle_message;
  root["adjustment"] = adjustment;

  Json images = Json::array();
  for (const PoseRecord& p : report.poses) {
    Json image;
    image["name"] = p.image_name;
    image["status"] = p.status;
    if (!p.message.empty()) image["message"] = p.message;
    image["source"] = p.source;
    image["points_used"] = p.points_used;
    image["points_rejected"] = p.points_rejected;
    if (p.status == "ok") {
      const Eigen::Quaterniond& q = p.world_from_cam.rotation;
      image["world_from_cam"] = {
          {"quaternion_wxyz", {Number(q.w()), Number(q.x()), Number(q.y()), Number(q.z())}},
          {"cam_in_world_m", Vector(p.world_from_cam.translation)}};
      image["omega_phi_kappa_deg"] = Vector(OmegaPhiKappaDeg(p.world_from_cam));
      image["sigma"] = {
          {"cam_in_world_m", Vector(p.sigma_cam_in_world_m)},
          {"rotation_in_world_deg", Vector(p.sigma_rotation_in_world_rad * (180.0 / kPi))},
          {"omega_phi_kappa_deg", Vector(p.sigma_omega_phi_kappa_rad * (180.0 / kPi))}};
      Json covariance = Json::array();
      for (int i = 0; i < 6; ++i) {
        Json row = Json::array();
        for (int j = 0; j < 6; ++j) row.push_back(Number(p.covariance(i, j)));
        covariance.push_back(row);
      }
      image["covariance_rotation_rad_position_m"] = covariance;
      image["rms_reprojection_px"] = Number(p.rms_reprojection_px);
      image["resection"] = {{"sigma0", Number(p.resection_sigma0)},
                            {"redundancy", p.resection_redundancy}};
    }
    Json rejected = Json::array();
    for (const ObservationResidual& r : report.residuals) {
      if (r.image_name != p.image_name || !r.rejected) continue;
      rejected.push_back({{"point_id", r.point_id},
                          {"line", r.source_line},
                          {"residual_px", {Number(r.residual_px.x()), Number(r.residual_px.y())}},
                          {"reason", r.reason}});
    }
    image["rejected_observations"] = rejected;
    images.push_back(image);
  }
  root["images"] = images;
  out << root.dump(2) << '\n';
  if (!out) throw std::runtime_error("poses.json: write failed");
}

void WritePointsCsv(std::ostream& out, const std::vector<PointRecord>& points) {
  out << "# boresight adjusted points in the world frame, metres; difference = adjusted - "
         "surveyed\n";
  const std::vector<std::string> header = {"id",
                                           "role",
                                           "x_m",
                                           "y_m",
                                           "z_m",
                                           "sigma_x_m",
                                           "sigma_y_m",
                                           "sigma_z_m",
                                           "difference_x_m",
                                           "difference_y_m",
                                           "difference_z_m",
                                           "observations"};
  WriteCsvRecord(out, header);
  for (const PointRecord& p : points) {
    const bool control = p.role != "tie";
    std::vector<std::string> row = {p.id, p.role};
    for (int i = 0; i < 3; ++i) row.push_back(Text(p.point_in_world_m[i]));
    for (int i = 0; i < 3; ++i) row.push_back(Text(p.sigma_in_world_m[i]));
    for (int i = 0; i < 3; ++i) row.push_back(control ? Text(p.adjusted_minus_surveyed_m[i]) : "");
    row.push_back(std::to_string(p.num_observations));
    WriteCsvRecord(out, row);
  }
  if (!out) throw std::runtime_error("points.csv: write failed");
}

void WriteResidualsCsv(std::ostream& out, const std::vector<ObservationResidual>& residuals) {
  out << "# boresight observation residuals: observed minus projected, pixels\n";
  const std::vector<std::string> header = {
      "image",         "point_id",      "line",           "u_px",     "v_px",
      "residual_u_px", "residual_v_px", "test_statistic", "rejected", "reason"};
  WriteCsvRecord(out, header);
  for (const ObservationResidual& r : residuals) {
    WriteCsvRecord(
        out, std::vector<std::string>{r.image_name, r.point_id, std::to_string(r.source_line),
                                      Text(r.observed_px.x()), Text(r.observed_px.y()),
                                      Text(r.residual_px.x()), Text(r.residual_px.y()),
                                      Text(r.test_statistic), r.rejected ? "1" : "0", r.reason});
  }
  if (!out) throw std::runtime_error("residuals.csv: write failed");
}

}  // namespace boresight
