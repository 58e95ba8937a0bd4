#include "calib/geodesy/geodetic.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <GeographicLib/Geocentric.hpp>

namespace boresight {
namespace {

std::string Describe(const Geodetic& point) {
  std::ostringstream text;
  text.precision(15);
  text << "(lat_deg = " << point.lat_deg << ", lon_deg = " << point.lon_deg
       << ", h_ellipsoid_m = " << point.h_ellipsoid_m << ")";
  return text.str();
}

}  // namespace

void CheckValidGeodetic(const Geodetic& point) {
  if (!std::isfinite(point.lat_deg) || point.lat_deg < -90.0 || point.lat_deg > 90.0) {
    throw std::invalid_argument("geodetic latitude outside [-90, 90] deg or not finite: " +
                                Describe(point));
  }
  if (!std::isfinite(point.lon_deg) || point.lon_deg < -360.0 || point.lon_deg > 360.0) {
    throw std::invalid_argument("geodetic longitude outside [-360, 360] deg or not finite: " +
                                Describe(point));
  }
  if (!std::isfinite(point.h_ellipsoid_m)) {
    throw std::invalid_argument("ellipsoidal height not finite: " + Describe(point));
  }
}

Eigen::Vector3d EcefFromGeodetic(const Geodetic& point) {
  CheckValidGeodetic(point);
  Eigen::Vector3d point_in_ecef_m;
  GeographicLib::Geocentric::WGS84().Forward(point.lat_deg, point.lon_deg, point.h_ellipsoid_m,
                                             point_in_ecef_m.x(), point_in_ecef_m.y(),
                                             point_in_ecef_m.z());
  return point_in_ecef_m;
}

Geodetic GeodeticFromEcef(const Eigen::Vector3d& point_in_ecef_m) {
  if (!point_in_ecef_m.allFinite()) {
    std::ostringstream text;
    text.precision(15);
    text << "ECEF point not finite: (" << point_in_ecef_m.x() << ", " << point_in_ecef_m.y() << ", "
         << point_in_ecef_m.z() << ") m";
    throw std::invalid_argument(text.str());
  }
  Geodetic point;
  GeographicLib::Geocentric::WGS84().Reverse(point_in_ecef_m.x(), point_in_ecef_m.y(),
                                             point_in_ecef_m.z(), point.lat_deg, point.lon_deg,
                                             point.h_ellipsoid_m);
  return point;
}

Eigen::Matrix3d EcefFromEnuRotation(const Geodetic& point) {
  CheckValidGeodetic(point);
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
  std::vector<double> row_major(9);
  GeographicLib::Geocentric::WGS84().Forward(point.lat_deg, point.lon_deg, point.h_ellipsoid_m, x_m,
                                             y_m, z_m, row_major);
  Eigen::Matrix3d ecef_from_enu;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) ecef_from_enu(row, col) = row_major[3 * row + col];
  }
  return ecef_from_enu;
}

}  // namespace boresight
