#include "calib/geodesy/utm.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include <GeographicLib/Constants.hpp>
#include <GeographicLib/UTMUPS.hpp>

#include "calib/geometry/angles.h"

namespace boresight {
namespace {

void CheckForcedZone(int forced_zone) {
  if (forced_zone == kStandardUtmZone) return;
  if (forced_zone < GeographicLib::UTMUPS::MINUTMZONE ||
      forced_zone > GeographicLib::UTMUPS::MAXUTMZONE) {
    throw std::invalid_argument("forced UTM zone " + std::to_string(forced_zone) + " is neither " +
                                std::to_string(kStandardUtmZone) +
                                " (standard zone) nor in [1, 60]");
  }
}

std::string Describe(const UtmPoint& point) {
  std::ostringstream text;
  text.precision(15);
  text << "(zone = " << point.zone << (point.northern ? " north" : " south")
       << ", easting_m = " << point.easting_m << ", northing_m = " << point.northing_m
       << ", h_ellipsoid_m = " << point.h_ellipsoid_m << ")";
  return text.str();
}

void CheckValidUtm(const UtmPoint& point) {
  if (point.zone < GeographicLib::UTMUPS::MINUTMZONE ||
      point.zone > GeographicLib::UTMUPS::MAXUTMZONE) {
    throw std::invalid_argument("UTM zone " + std::to_string(point.zone) +
                                " outside [1, 60]: " + Describe(point));
  }
  if (!std::isfinite(point.easting_m) || !std::isfinite(point.northing_m) ||
      !std::isfinite(point.h_ellipsoid_m)) {
    throw std::invalid_argument("UTM point not finite: " + Describe(point));
  }
}

// GeographicLib's forward projection with our checks; its own errors become invalid_argument.
void Forward(const Geodetic& point, int forced_zone, UtmPoint& utm, UtmGridFactors& factors) {
  CheckValidGeodetic(point);
  CheckForcedZone(forced_zone);
  // UTMUPS::UTM picks the standard UTM zone (never UPS) when no zone is forced.
  const int setzone = forced_zone == kStandardUtmZone ? GeographicLib::UTMUPS::UTM : forced_zone;
  double convergence_deg = 0.0;
  try {
    GeographicLib::UTMUPS::Forward(point.lat_deg, point.lon_deg, utm.zone, utm.northern,
                                   utm.easting_m, utm.northing_m, convergence_deg,
                                   factors.scale_factor, setzone);
  } catch (const GeographicLib::GeographicErr& error) {
    throw std::invalid_argument(std::string("UTM projection failed: ") + error.what());
  }
  utm.h_ellipsoid_m = point.h_ellipsoid_m;
  factors.meridian_convergence_rad = RadFromDeg(convergence_deg);
}

void Reverse(const UtmPoint& utm, Geodetic& point, UtmGridFactors& factors) {
  CheckValidUtm(utm);
  double convergence_deg = 0.0;
  try {
    GeographicLib::UTMUPS::Reverse(utm.zone, utm.northern, utm.easting_m, utm.northing_m,
                                   point.lat_deg, point.lon_deg, convergence_deg,
                                   factors.scale_factor);
  } catch (const GeographicLib::GeographicErr& error) {
    throw std::invalid_argument(std::string("UTM point outside the zone's limits: ") +
                                Describe(utm) + ": " + error.what());
  }
  point.h_ellipsoid_m = utm.h_ellipsoid_m;
  factors.meridian_convergence_rad = RadFromDeg(convergence_deg);
}

}  // namespace

UtmPoint UtmFromGeodetic(const Geodetic& point, int forced_zone) {
  UtmPoint utm;
  UtmGridFactors factors;
  Forward(point, forced_zone, utm, factors);
  return utm;
}

Geodetic GeodeticFromUtm(const UtmPoint& point) {
  Geodetic geodetic;
  UtmGridFactors factors;
  Reverse(point, geodetic, factors);
  return geodetic;
}

UtmGridFactors UtmGridFactorsFromGeodetic(const Geodetic& point, int forced_zone) {
  UtmPoint utm;
  UtmGridFactors factors;
  Forward(point, forced_zone, utm, factors);
  return factors;
}

UtmGridFactors UtmGridFactorsFromUtm(const UtmPoint& point) {
  Geodetic geodetic;
  UtmGridFactors factors;
  Reverse(point, geodetic, factors);
  return factors;
}

double TrueFromGridAzimuthRad(double grid_azimuth_rad, double meridian_convergence_rad) {
  return WrapTo2PiRad(grid_azimuth_rad + meridian_convergence_rad);
}

double GridFromTrueAzimuthRad(double true_azimuth_rad, double meridian_convergence_rad) {
  return WrapTo2PiRad(true_azimuth_rad - meridian_convergence_rad);
}

}  // namespace boresight
