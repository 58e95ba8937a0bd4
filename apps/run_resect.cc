// `boresight resect`: camera poses from control points, by per-image resection and an optional
// bundle adjustment with self-calibration. Writes poses.csv, poses.json, residuals.csv and the
// adjusted camera.yaml into the output folder and prints a summary table.
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>

#include <CLI/CLI.hpp>

#include "apps/command.h"
#include "apps/output_file.h"
#include "apps/resect_job.h"
#include "apps/version.h"
#include "apps/yaml_fields.h"
#include "calib/camera/intrinsics_validation.h"
#include "calib/geometry/angles.h"
#include "io/camera_yaml.h"
#include "io/control_points_io.h"
#include "io/input_error.h"
#include "io/poses_writer.h"
#include "sfm_bridge/colmap_camera.h"

namespace boresight::apps {
namespace {

// An invalid COLMAP camera file; its message already names the file and line.
struct CameraFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

CameraIntrinsics ReadCamera(const std::string& path) {
  if (std::filesystem::path(path).extension() == ".txt") {
    std::ifstream in(path);
    if (!in) throw InputError(path, 0, "", "cannot open the file");
    std::vector<ColmapCamera> cameras;
    try {
      cameras = ReadColmapCamerasText(in, path);
    } catch (const std::runtime_error& e) {
      throw CameraFileError(e.what());
    }
    if (cameras.empty()) throw InputError(path, 0, "", "no camera in the file");
    if (cameras.size() > 1) {
      std::cerr << "note: " << path << " holds " << cameras.size()
                << " cameras; using the first (camera_id " << cameras.front().camera_id << ")\n";
    }
    try {
      return IntrinsicsFromColmap(cameras.front());
    } catch (const std::runtime_error& e) {
      throw CameraFileError(path + ": " + e.what());
    }
  }
  return ReadCameraYaml(std::filesystem::path(path));
}

PoseRecord RecordFromResection(const ResectionResult& r) {
  PoseRecord p;
  p.image_name = r.image_name;
  p.status = SolveStatusName(r.status);
  p.message = r.message;
  p.source = "resection";
  p.world_from_cam = r.world_from_cam;
  p.covariance = r.covariance;
  p.points_used = r.num_used;
  p.points_rejected = r.num_rejected;
  p.rms_reprojection_px = r.rms_reprojection_px;
  p.resection_sigma0 = r.sigma0;
  p.resection_redundancy = r.redundancy;
  return p;
}

void FillSigmas(PoseRecord* p) {
  p->sigma_rotation_in_world_rad = p->covariance.diagonal().head<3>().cwiseMax(0.0).cwiseSqrt();
  p->sigma_cam_in_world_m = p->covariance.diagonal().tail<3>().cwiseMax(0.0).cwiseSqrt();
  p->sigma_omega_phi_kappa_rad =
      OmegaPhiKappaSigmaRad(p->world_from_cam.rotation, p->covariance.topLeftCorner<3, 3>());
}

void PrintTable(const std::vector<PoseRecord>& poses, std::ostream& out) {
  out << std::left << std::setw(16) << "image" << std::setw(16) << "status" << std::right
      << std::setw(5) << "used" << std::setw(5) << "rej" << std::setw(9) << "rms_px"
      << std::setw(11) << "x_m" << std::setw(11) << "y_m" << std::setw(10) << "z_m" << std::setw(9)
      << "omega" << std::setw(9) << "phi" << std::setw(9) << "kappa" << std::setw(9) << "s_xyz_mm"
      << std::setw(9) << "s_ang_deg"
      << "\n";
  out << std::fixed;
  for (const PoseRecord& p : poses) {
    out << std::left << std::setw(16) << p.image_name << std::setw(16) << p.status << std::right
        << std::setw(5) << p.points_used << std::setw(5) << p.points_rejected;
    if (p.status != "ok") {
      out << "  " << p.message << "\n";
      continue;
    }
    const OmegaPhiKappa opk = OmegaPhiKappaFromWorldFromCamPhoto(
        p.world_from_cam.rotation.toRotationMatrix() * CamPhotoFromCam().transpose());
    const Eigen::Vector3d& c = p.world_from_cam.translation;
    out << std::setprecision(3) << std::setw(9) << p.rms_reprojection_px << std::setw(11) << c.x()
        << std::setw(11) << c.y() << std::setw(10) << c.z() << std::setw(9)
        << DegFromRad(opk.omega_rad) << std::setw(9) << DegFromRad(opk.phi_rad) << std::setw(9)
        << DegFromRad(opk.kappa_rad) << std::setprecision(1) << std::setw(10)
        << 1000.0 * p.sigma_cam_in_world_m.norm() << std::setprecision(4) << std::setw(10)
        << DegFromRad(p.sigma_omega_phi_kappa_rad.norm()) << "\n";
  }
  out.unsetf(std::ios::fixed);
}

// The self-calibrated terms with their sigmas, and the check points' differences to the survey.
void PrintCameraAndCheckPoints(const ResectReport& report, const std::vector<PointRecord>& points,
                               std::ostream& out) {
  bool any = false;
  for (const IntrinsicTerm& t : report.intrinsic_terms) {
    if (!t.estimated) continue;
    if (!any) out << "self-calibration:";
    any = true;
    out << "  " << t.name << " = " << std::setprecision(6) << t.value << " +- "
        << std::setprecision(2) << t.sigma;
  }
  if (any) out << "\n";
  for (const PointRecord& p : points) {
    if (p.role != "free") continue;
    out << "check point " << p.id << ": adjusted - surveyed = (" << std::fixed
        << std::setprecision(4) << p.adjusted_minus_surveyed_m.x() << ", "
        << p.adjusted_minus_surveyed_m.y() << ", " << p.adjusted_minus_surveyed_m.z()
        << ") m, sigma (" << p.sigma_in_world_m.x() << ", " << p.sigma_in_world_m.y() << ", "
        << p.sigma_in_world_m.z() << ") m\n";
    out.unsetf(std::ios::fixed);
  }
}

int Resect(const ResectJob& job) {
  std::vector<std::string> warnings;
  const std::vector<ControlPoint> control = ReadControlPointsCsv(job.control, &warnings);
  const std::vector<ImageObservation> observations =
      ReadObservationsCsv(job.observations, &warnings);
  const CameraIntrinsics camera = ReadCamera(job.camera);
  try {
    ValidateIntrinsics(camera);
  } catch (const std::invalid_argument& e) {
    throw InputError(job.camera, 0, "", e.what());
  }
  ObservationCheckOptions check;
  check.allow_tie_points = job.allow_tie_points;
  ValidateObservations(observations, control, camera, job.observations, check);
  for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";

  std::map<std::string, ControlPoint> control_by_id;
  for (const ControlPoint& p : control) control_by_id[p.id] = p;
  std::map<std::string, std::vector<ImageObservation>> by_image;
  for (const ImageObservation& o : observations) by_image[o.image_name].push_back(o);
  std::cerr << "read " << control.size() << " control points, " << observations.size()
            << " observations in " << by_image.size() << " images\n";

  // Per-image resection.
  std::vector<ResectionResult> resections;
  size_t done = 0;
  for (const auto& [name, own] : by_image) {
    resections.push_back(ResectImage(name, own, control_by_id, camera, job.resection));
    ++done;
    if (done % 50 == 0 || done == by_image.size()) {
      std::cerr << "resected " << done << "/" << by_image.size() << " images\n";
    }
  }
  std::vector<PoseRecord> poses;
  std::vector<ObservationResidual> residuals;
  BundleAdjustmentInput input;
  input.camera = camera;
  input.control_points = control_by_id;
  std::set<std::string> solved;
  for (const ResectionResult& r : resections) {
    poses.push_back(RecordFromResection(r));
    residuals.insert(residuals.end(), r.residuals.begin(), r.residuals.end());
    if (r.status == SolveStatus::kOk) {
      input.images.push_back({r.image_name, r.world_from_cam});
      solved.insert(r.image_name);
    }
  }
  if (solved.empty()) {
    std::cerr << "error: no image could be resected\n";
    PrintTable(poses, std::cerr);
    return kExitSolveFailed;
  }

  ResectReport report;
  report.software_version = kVersion;
  report.world_frame = job.world_frame;
  report.camera = camera;
  report.inputs = {
      {"control", job.control}, {"observations", job.observations}, {"camera", job.camera}};
  std::vector<PointRecord> points;
  const bool run_bundle = job.bundle_adjustment;
  if (run_bundle) {
    for (const ImageObservation& o : observations) {
      if (solved.count(o.image_name) != 0) input.observations.push_back(o);
    }
    BundleAdjustmentOptions bundle = job.bundle;
    bundle.num_threads = job.num_threads;
    std::cerr << "bundle adjustment of " << input.images.size() << " images\n";
    const BundleAdjustmentResult ba = RunBundleAdjustment(input, bundle);
    report.bundle_message = ba.message;
    if (!ba.success) {
      std::cerr << "error: bundle adjustment failed: " << ba.message << "\n";
      return kExitSolveFailed;
    }
    for (const BundlePointResult& point : ba.points) {
      points.push_back({point.id, point.role, point.point_in_world_m, point.sigma_in_world_m,
                        point.adjusted_minus_surveyed_m, point.num_observations});
    }
    report.bundle_adjusted = true;
    report.bundle_sigma0 = ba.sigma0;
    report.bundle_redundancy = ba.redundancy;
    report.camera = ba.camera;
    residuals = ba.residuals;
    for (const ResectionResult& r : resections) {
      if (r.status == SolveStatus::kOk) continue;
      residuals.insert(residuals.end(), r.residuals.begin(), r.residuals.end());
    }
    std::map<std::string, const BundleImageResult*> adjusted;
    for (const BundleImageResult& image : ba.images) adjusted[image.name] = &image;
    for (PoseRecord& p : poses) {
      const auto it = adjusted.find(p.image_name);
      if (it == adjusted.end()) continue;
      p.source = "bundle_adjustment";
      p.world_from_cam = it->second->world_from_cam;
      p.covariance = it->second->covariance;
      p.points_used = it->second->num_used;
      p.points_rejected = it->second->num_rejected;
      p.rms_reprojection_px = it->second->rms_reprojection_px;
    }
    std::vector<int> estimated_index;
    for (int i = 0; i < kBundleCameraSize; ++i) {
      report.intrinsic_terms.push_back({kBundleCameraTermNames[i], ba.camera_block[i],
                                        ba.camera_block_sigma[i], ba.camera_block_estimated[i]});
      if (ba.camera_block_estimated[i]) estimated_index.push_back(i);
    }
    for (int i : estimated_index) {
      std::vector<double> row;
      row.reserve(estimated_index.size());
      for (int j : estimated_index) row.push_back(ba.camera_correlation(i, j));
      report.intrinsic_correlation.push_back(row);
    }
  }
  for (PoseRecord& p : poses) {
    if (p.status == "ok") FillSigmas(&p);
  }
  report.poses = poses;
  report.residuals = residuals;

  const std::filesystem::path out(job.out);
  std::filesystem::create_directories(out);
  WriteFileAtomically(out / "poses.csv", [&](std::ostream& s) { WritePosesCsv(s, poses); });
  WriteFileAtomically(out / "poses.json", [&](std::ostream& s) { WritePosesJson(s, report); });
  if (report.bundle_adjusted) {
    WriteFileAtomically(out / "points.csv", [&](std::ostream& s) { WritePointsCsv(s, points); });
  }
  WriteFileAtomically(out / "residuals.csv",
                      [&](std::ostream& s) { WriteResidualsCsv(s, residuals); });
  WriteFileAtomically(out / "camera.yaml", [&](std::ostream& s) {
    CameraYamlWriteOptions options;
    options.comment = report.bundle_adjusted && !job.bundle.self_calibrate.empty()
                          ? "camera adjusted by boresight resect (self-calibration)"
                          : "camera used by boresight resect (not adjusted)";
    static constexpr const char* kYamlKey[kBundleCameraSize] = {
        "fx_px", "", "cx_px", "cy_px", "k1", "k2", "p1", "p2", "k3"};
    for (const IntrinsicTerm& t : report.intrinsic_terms) {
      const int i = static_cast<int>(&t - report.intrinsic_terms.data());
      if (t.estimated && kYamlKey[i][0] != '\0') options.sigma_by_key[kYamlKey[i]] = t.sigma;
    }
    WriteCameraYaml(s, report.camera, options);
  });

  PrintTable(poses, std::cout);
  PrintCameraAndCheckPoints(report, points, std::cout);
  const size_t failed = poses.size() - solved.size();
  int rejected = 0;
  for (const ObservationResidual& r : residuals) rejected += r.rejected ? 1 : 0;
  std::cout << solved.size() << " of " << poses.size() << " images oriented";
  if (failed > 0) std::cout << " (" << failed << " failed, see above)";
  std::cout << "; " << rejected << " observations rejected (listed in residuals.csv)";
  if (report.bundle_adjusted) {
    std::cout << "; bundle adjustment sigma0 " << std::setprecision(3) << report.bundle_sigma0
              << ", redundancy " << report.bundle_redundancy;
  }
  std::cout << "\nwritten: " << (out / "poses.csv").string() << ", poses.json, residuals.csv, "
            << (report.bundle_adjusted ? "points.csv, " : "") << "camera.yaml\n";
  return kExitOk;
}

}  // namespace

int RunResect(int argc, char** argv) {
  CLI::App app{
      "Camera poses from surveyed control points: per-image resection, then a bundle "
      "adjustment (optionally self-calibrating the camera).",
      "boresight resect"};
  ResectJob job;
  std::string config;
  std::string self_calibrate;
  bool no_bundle = false;
  app.add_option("--config", config, "campaign YAML file (every option has a key)");
  app.add_option("--control", job.control, "control_points.csv (id,x_m,y_m,z_m[,sigma_*_m])");
  app.add_option("--observations", job.observations, "observations.csv (image,point_id,u_px,v_px)");
  app.add_option("--camera", job.camera, "camera.yaml, or a COLMAP cameras.txt");
  app.add_option("--out", job.out, "output folder");
  app.add_option("--self-calibrate", self_calibrate,
                 "comma list of f,aspect,cx,cy,k1,k2,p1,p2,k3 to estimate");
  app.add_flag("--no-bundle-adjustment", no_bundle, "resection only");
  app.add_option("--threads", job.num_threads, "solver threads");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  try {
    if (!config.empty()) {
      // The file first, then the command line on top of it.
      ResectJob from_file;
      ApplyResectConfig(config, &from_file);
      if (job.control.empty()) job.control = from_file.control;
      if (job.observations.empty()) job.observations = from_file.observations;
      if (job.camera.empty()) job.camera = from_file.camera;
      if (job.out.empty()) job.out = from_file.out;
      if (app.count("--threads") == 0) job.num_threads = from_file.num_threads;
      job.world_frame = from_file.world_frame;
      job.bundle_adjustment = from_file.bundle_adjustment;
      job.allow_tie_points = from_file.allow_tie_points;
      job.resection = from_file.resection;
      job.bundle = from_file.bundle;
    }
    if (!self_calibrate.empty()) job.bundle.self_calibrate = SplitList(self_calibrate);
    if (no_bundle) job.bundle_adjustment = false;
    job.Check();
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitUsage;
  }
  try {
    return Resect(job);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitInputError;
  } catch (const CameraFileError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitInputError;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace boresight::apps
