// UTM grid coordinates on the WGS84 ellipsoid (GeographicLib's UTMUPS, UTM part only).
//
// Frame `utm`: the transverse Mercator grid of one UTM zone (1..60, central meridian
// 6 * zone - 183 deg) and hemisphere. Easting has a false easting of 500000 m at the central
// meridian; northing is 0 m at the equator in the northern hemisphere and 10000000 m at the
// equator in the southern hemisphere (false northing). A third axis, when needed, is the
// ellipsoidal height, passed through unchanged. Units: metres; angles in radians.
//
// Zones: by default the standard zone of the point, including the Norway (32V widened) and
// Svalbard (31X, 33X, 35X, 37X widened) exceptions; a caller may force any zone the point fits in
// (within the extended limits: easting [0, 1000] km, northing [-9100, 9600] km north, [900, 19600]
// km south). The hemisphere is that of the latitude (the equator counts as northern). Beyond the
// official UTM band [-80, 84) deg the standard zone continues towards the poles until the northing
// limits above (about 86 N and 82 S near a central meridian); the polar UPS grid is not supported,
// and points outside those limits throw.
//
// Meridian convergence gamma: the bearing of grid north, measured clockwise from true north, at
// the point. A direction with grid azimuth alpha_grid (clockwise from grid north) has the true
// azimuth alpha_true = alpha_grid + gamma. Scale factor k: grid distance / ellipsoid distance
// for a short line at the point (0.9996 on the central meridian).
#pragma once

#include "calib/geodesy/geodetic.h"

namespace boresight {

// Value of `forced_zone` that selects the standard zone of the point.
inline constexpr int kStandardUtmZone = -1;

struct UtmPoint {
  int zone = 0;                // UTM zone, 1..60
  bool northern = true;        // hemisphere: true = north (false northing 0 m)
  double easting_m = 0.0;      // grid easting, metres, including the 500000 m false easting
  double northing_m = 0.0;     // grid northing, metres, including the false northing
  double h_ellipsoid_m = 0.0;  // height above the WGS84 ellipsoid, metres, unchanged
};

struct UtmGridFactors {
  double meridian_convergence_rad = 0.0;  // gamma: bearing of grid north from true north
  double scale_factor = 1.0;              // k: grid distance per ellipsoid distance
};

// UTM coordinates of a geodetic point in its standard zone or in `forced_zone` (1..60).
// Throws std::invalid_argument for an invalid point (see CheckValidGeodetic), a forced_zone
// that is neither kStandardUtmZone nor in 1..60, or a point outside the zone's limits.
UtmPoint UtmFromGeodetic(const Geodetic& point, int forced_zone = kStandardUtmZone);

// Geodetic coordinates of a UTM point; longitude in [-180, 180]. Throws std::invalid_argument
// for a zone outside 1..60, non-finite values, or easting/northing outside the limits above.
Geodetic GeodeticFromUtm(const UtmPoint& point);

// Meridian convergence and scale of the UTM projection at a geodetic point, in its standard zone
// or in `forced_zone`. Throws as UtmFromGeodetic.
UtmGridFactors UtmGridFactorsFromGeodetic(const Geodetic& point,
                                          int forced_zone = kStandardUtmZone);
// The same at a UTM point, in that point's zone. Throws as GeodeticFromUtm.
UtmGridFactors UtmGridFactorsFromUtm(const UtmPoint& point);

// alpha_true = alpha_grid + gamma, wrapped to [0, 2 pi).
double TrueFromGridAzimuthRad(double grid_azimuth_rad, double meridian_convergence_rad);
// alpha_grid = alpha_true - gamma, wrapped to [0, 2 pi).
double GridFromTrueAzimuthRad(double true_azimuth_rad, double meridian_convergence_rad);

}  // namespace boresight
