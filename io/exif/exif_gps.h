// Decoding the EXIF GPS IFD (Exif.GPSInfo.*) into ExifGps (photo_exif.h), with every unusable tag
// reported through ExifTags. Latitude/longitude from degree, minute, second rationals with the sign
// of their Ref letters; altitude signed by GPSAltitudeRef (1 = below sea level); GPSDateStamp +
// GPSTimeStamp (UTC) into seconds since 1970 UTC; GPSImgDirection in radians.
#pragma once

#include "io/exif/exif_tags.h"
#include "io/exif/photo_exif.h"

namespace boresight::exif_internal {

ExifGps DecodeExifGps(const ExifTags& tags);

}  // namespace boresight::exif_internal
