// Geodetic coordinates on the WGS84 ellipsoid and their conversion to and from ECEF.
//
// Datum: WGS84 (a = 6378137 m, f = 1/298.257223563), always; no other ellipsoid is used.
// Frames: `ecef` (WGS84 Earth-centred, Earth-fixed: origin at the centre of the ellipsoid, z along
// the rotation axis towards the north pole, x through latitude 0 and longitude 0, y completing a
// right-handed frame), metres.
//
// `Geodetic` is the geodetic input/output boundary type: latitude and longitude are in degrees
// there (as every GNSS log and file gives them), the height is metres above the ellipsoid (not
// above the geoid or mean sea level). Code that computes converts at this boundary.
#pragma once

#include <Eigen/Core>

namespace boresight {

struct Geodetic {
  double lat_deg = 0.0;        // geodetic latitude, degrees, [-90, 90], positive north
  double lon_deg = 0.0;        // longitude, degrees, [-360, 360], positive east of Greenwich
  double h_ellipsoid_m = 0.0;  // height above the WGS84 ellipsoid, metres
};

// Throws std::invalid_argument naming the offending value when the latitude is outside
// [-90, 90], the longitude outside [-360, 360] or any field is not finite.
void CheckValidGeodetic(const Geodetic& point);

// point_in_ecef_m of a geodetic point. Throws as CheckValidGeodetic.
Eigen::Vector3d EcefFromGeodetic(const Geodetic& point);

// Geodetic coordinates of an ECEF point; longitude in [-180, 180]. Where several solutions
// exist, the one with the smallest |height| (the closest point on the ellipsoid) is returned. On
// the rotation axis the longitude is 0. Throws std::invalid_argument for a non-finite input.
Geodetic GeodeticFromEcef(const Eigen::Vector3d& point_in_ecef_m);

// ecef_from_enu rotation of the local east-north-up frame at (lat, lon): its columns are the
// east, north and up (ellipsoid normal) unit vectors expressed in ECEF. The height does not
// matter. Throws as CheckValidGeodetic.
Eigen::Matrix3d EcefFromEnuRotation(const Geodetic& point);

}  // namespace boresight
