// Frame tokens of the project, defined once.
//
// Every transform is named `a_from_b` and maps coordinates expressed in frame b to frame a:
//   point_in_a = a_from_b * point_in_b,   a_from_c = a_from_b * b_from_c.
// Points and vectors are named `thing_in_frame`, with their unit (`cam_in_imu_m`).
// The tokens below are the only frame names the code uses; docs/conventions.md describes them.
#pragma once

#include <string_view>

namespace boresight::frames {

// WGS84 Earth-centred, Earth-fixed, metres.
inline constexpr std::string_view kEcef = "ecef";
// Local east-north-up tangent frame at a named geodetic origin.
inline constexpr std::string_view kEnu = "enu";
// Local north-east-down tangent frame at the same origin.
inline constexpr std::string_view kNed = "ned";
// Frame of the control points (local_enu, utm, geodetic or target), right-handed, metres.
inline constexpr std::string_view kWorld = "world";
// IMU axes as the log reports them: x forward, y right, z down of the box.
inline constexpr std::string_view kImu = "imu";
// Camera optical frame (OpenCV/COLMAP): x right, y down, z along the optical axis.
inline constexpr std::string_view kCam = "cam";
// Photogrammetric camera frame: x right, y up, z backwards (omega/phi/kappa output only).
inline constexpr std::string_view kCamPhoto = "cam_photo";
// GNSS antenna phase centre (a point, no axes).
inline constexpr std::string_view kAntenna = "antenna";

}  // namespace boresight::frames
