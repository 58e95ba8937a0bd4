// COLMAP cameras: the text file cameras.txt, and the mapping of COLMAP's camera models onto the
// project's pinhole + Brown-Conrady model (calib/camera/camera.h).
//
// cameras.txt holds one camera per line, `CAMERA_ID MODEL WIDTH HEIGHT PARAMS[]`, separated by
// spaces; lines starting with '#' and empty lines are skipped. Parameters are in COLMAP's order for
// the model, focal lengths and principal point in pixels, distortion dimensionless.
//
// PIXEL CONVENTION. COLMAP puts the upper-left image corner at (0, 0), so the centre of the
// top-left pixel is (0.5, 0.5): COLMAP's doc/database.rst ("Keypoints and Descriptors": "COLMAP
// uses the convention that the upper left image corner has coordinate (0, 0) and the center of the
// upper left most pixel has coordinate (0.5, 0.5)") and the comment above the camera models in
// src/colmap/sensor/models.h ("the upper left pixel center has coordinate (0.5, 0.5) and the lower
// right pixel center has the coordinate (width - 0.5, height - 0.5)"); COLMAP's default principal
// point is (width / 2, height / 2). The project puts that pixel centre at (0, 0) (OpenCV), so
//   cx_px = cx_colmap - 0.5,  cy_px = cy_colmap - 0.5,  pixel_px = colmap_pixel - (0.5, 0.5).
// This file is the only place that converts; ColmapCamera always holds COLMAP's values.
//
// Model mapping (COLMAP parameter order -> CameraIntrinsics):
//   SIMPLE_PINHOLE  f, cx, cy                        fx = fy = f
//   PINHOLE         fx, fy, cx, cy
//   SIMPLE_RADIAL   f, cx, cy, k                     k1 = k
//   RADIAL          f, cx, cy, k1, k2
//   OPENCV          fx, fy, cx, cy, k1, k2, p1, p2
//   FULL_OPENCV     fx, fy, cx, cy, k1, k2, p1, p2, k3, k4, k5, k6   only with k4 = k5 = k6 = 0
// COLMAP's OpenCV distortion is OpenCV's (src/colmap/sensor/models/opencv.h), so p1 and p2 keep
// their meaning. OPENCV_FISHEYE, FOV, SIMPLE_RADIAL_FISHEYE, RADIAL_FISHEYE and
// THIN_PRISM_FISHEYE are read but do not map onto the project's model.
#pragma once

#include <cstdint>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "calib/camera/camera.h"

namespace boresight {

// Offset between COLMAP's pixel coordinates and the project's: colmap = project + 0.5.
inline constexpr double kColmapPixelOffsetPx = 0.5;

// A pixel of the project (centre of the top-left pixel at (0, 0)) from a COLMAP pixel (that centre
// at (0.5, 0.5)), and back. For keypoints of images.txt and the like.
inline Eigen::Vector2d PixelFromColmapPixel(const Eigen::Vector2d& colmap_pixel_px) {
  return colmap_pixel_px - Eigen::Vector2d::Constant(kColmapPixelOffsetPx);
}
inline Eigen::Vector2d ColmapPixelFromPixel(const Eigen::Vector2d& pixel_px) {
  return pixel_px + Eigen::Vector2d::Constant(kColmapPixelOffsetPx);
}

// One line of cameras.txt, as COLMAP stores it.
struct ColmapCamera {
  uint32_t camera_id = 0;      // COLMAP's CAMERA_ID
  std::string model;           // COLMAP model name, e.g. "SIMPLE_RADIAL"
  int width_px = 0;            // image width in pixels, > 0
  int height_px = 0;           // image height in pixels, > 0
  std::vector<double> params;  // COLMAP's order for `model`, principal point in COLMAP's pixels
};

// Number of parameters of a COLMAP camera model (COLMAP model ids 0..10), nullopt for a name that
// is not one of them.
std::optional<int> ColmapModelNumParams(std::string_view model);

// Reads cameras.txt. Every problem throws std::runtime_error reading
//   "<source_name>:<line>: <reason>"
// for: too few fields, a camera id that is not an unsigned 32-bit integer, an unknown model, a
// width or height that is not a positive integer, a wrong number of parameters, a parameter that
// is not a finite number, a camera id defined twice. Cameras come in file order.
std::vector<ColmapCamera> ReadColmapCamerasText(std::istream& input,
                                                const std::string& source_name);

// Writes cameras.txt with COLMAP's header comment and one line per camera, numbers as the shortest
// text that reads back to the same double, so reading the output gives `cameras` exactly. Throws
// std::invalid_argument for a camera that would not read back (unknown model, wrong parameter
// count, non-positive size, non-finite parameter, duplicate id) before writing anything, and
// std::runtime_error when the stream fails.
void WriteColmapCamerasText(std::ostream& output, const std::vector<ColmapCamera>& cameras);

// The project's intrinsics of a COLMAP camera (table above, principal point shifted by -0.5 px).
// Throws std::runtime_error naming the camera id and model when the model does not map onto ours
// (fisheye, FOV, thin-prism models; FULL_OPENCV with k4, k5 or k6 non-zero), the parameter count
// is wrong, or the result fails ValidateIntrinsics (intrinsics_validation.h).
CameraIntrinsics IntrinsicsFromColmap(const ColmapCamera& camera);

// The smallest COLMAP camera that represents `intrinsics` exactly, with id `camera_id`:
// SIMPLE_PINHOLE or PINHOLE without distortion (by fx == fy), SIMPLE_RADIAL or RADIAL for radial
// k1 (and k2) with fx == fy, OPENCV when k3 == 0, else FULL_OPENCV with k4 = k5 = k6 = 0. The
// principal point is shifted by +0.5 px (which can round its last bit). Throws
// std::invalid_argument when ValidateIntrinsics does.
ColmapCamera ColmapFromIntrinsics(const CameraIntrinsics& intrinsics, uint32_t camera_id);

}  // namespace boresight
