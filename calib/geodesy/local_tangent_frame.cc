#include "calib/geodesy/local_tangent_frame.h"

#include <sstream>
#include <stdexcept>

#include "calib/geometry/rotation.h"

namespace boresight {
namespace {

void CheckFinite(const Eigen::Vector3d& point_m, const char* frame) {
  if (point_m.allFinite()) return;
  std::ostringstream text;
  text.precision(15);
  text << "point in " << frame << " not finite: (" << point_m.x() << ", " << point_m.y() << ", "
       << point_m.z() << ") m";
  throw std::invalid_argument(text.str());
}

}  // namespace

LocalTangentFrame::LocalTangentFrame(const Geodetic& origin)
    : origin_(origin),
      origin_in_ecef_m_(EcefFromGeodetic(origin)),
      ecef_from_enu_(EcefFromEnuRotation(origin)) {}

Eigen::Matrix3d LocalTangentFrame::ecef_from_ned() const { return ecef_from_enu_ * EnuFromNed(); }

Rigid3d LocalTangentFrame::ecef_from_enu_pose() const {
  return {ecef_from_enu_, origin_in_ecef_m_};
}

Rigid3d LocalTangentFrame::ecef_from_ned_pose() const {
  return {ecef_from_ned(), origin_in_ecef_m_};
}

Eigen::Vector3d LocalTangentFrame::EnuFromGeodetic(const Geodetic& point) const {
  // enu_from_ecef = ecef_from_enu^T; the difference is formed first to keep precision.
  return ecef_from_enu_.transpose() * (EcefFromGeodetic(point) - origin_in_ecef_m_);
}

Geodetic LocalTangentFrame::GeodeticFromEnu(const Eigen::Vector3d& point_in_enu_m) const {
  CheckFinite(point_in_enu_m, "enu");
  return GeodeticFromEcef(ecef_from_enu_ * point_in_enu_m + origin_in_ecef_m_);
}

Eigen::Vector3d LocalTangentFrame::NedFromGeodetic(const Geodetic& point) const {
  // EnuFromNed() is a permutation with a sign flip: its transpose is ned_from_enu, exactly.
  return EnuFromNed().transpose() * EnuFromGeodetic(point);
}

Geodetic LocalTangentFrame::GeodeticFromNed(const Eigen::Vector3d& point_in_ned_m) const {
  CheckFinite(point_in_ned_m, "ned");
  return GeodeticFromEnu(EnuFromNed() * point_in_ned_m);
}

}  // namespace boresight
