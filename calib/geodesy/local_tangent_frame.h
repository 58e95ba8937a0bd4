// Local tangent frames (ENU and NED) at a geodetic origin on the WGS84 ellipsoid.
//
// Frames, all in metres:
//   `ecef` WGS84 Earth-centred, Earth-fixed (see geodetic.h).
//   `enu`  origin at the geodetic origin point, x east, y north, z up along the ellipsoid normal
//          (not the plumb line: the deflection of the vertical is ignored). x-y is the plane
//          tangent to the ellipsoid through the origin, so points away from the origin get a
//          negative up coordinate from the Earth's curvature.
//   `ned`  the same origin, x north, y east, z down: point_in_enu = EnuFromNed() * point_in_ned
//          with EnuFromNed() of calib/geometry/rotation.h, exactly.
// Transforms follow the project naming: point_in_ecef = ecef_from_enu * point_in_enu + origin.
// The geodetic points are the degree-valued boundary type `Geodetic`.
// The conversions are those of GeographicLib's LocalCartesian with the WGS84 ellipsoid.
#pragma once

#include <Eigen/Core>

#include "calib/geodesy/geodetic.h"
#include "calib/geometry/rigid3.h"

namespace boresight {

class LocalTangentFrame {
 public:
  // Throws std::invalid_argument (see CheckValidGeodetic) for an invalid origin.
  explicit LocalTangentFrame(const Geodetic& origin);

  [[nodiscard]] const Geodetic& origin() const { return origin_; }
  [[nodiscard]] const Eigen::Vector3d& origin_in_ecef_m() const { return origin_in_ecef_m_; }

  // Rotations: columns are the local axes expressed in ECEF.
  [[nodiscard]] const Eigen::Matrix3d& ecef_from_enu() const { return ecef_from_enu_; }
  [[nodiscard]] Eigen::Matrix3d ecef_from_ned() const;

  // Full rigid transforms (rotation above, translation = origin_in_ecef_m).
  [[nodiscard]] Rigid3d ecef_from_enu_pose() const;
  [[nodiscard]] Rigid3d ecef_from_ned_pose() const;

  // point_in_enu_m of a geodetic point. Throws as CheckValidGeodetic.
  [[nodiscard]] Eigen::Vector3d EnuFromGeodetic(const Geodetic& point) const;
  // Geodetic coordinates of point_in_enu_m. Throws std::invalid_argument if it is not finite.
  [[nodiscard]] Geodetic GeodeticFromEnu(const Eigen::Vector3d& point_in_enu_m) const;

  // point_in_ned_m of a geodetic point. Throws as CheckValidGeodetic.
  [[nodiscard]] Eigen::Vector3d NedFromGeodetic(const Geodetic& point) const;
  // Geodetic coordinates of point_in_ned_m. Throws std::invalid_argument if it is not finite.
  [[nodiscard]] Geodetic GeodeticFromNed(const Eigen::Vector3d& point_in_ned_m) const;

 private:
  Geodetic origin_;
  Eigen::Vector3d origin_in_ecef_m_;
  Eigen::Matrix3d ecef_from_enu_;
};

}  // namespace boresight
