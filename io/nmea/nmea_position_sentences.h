// Decoders of the NMEA 0183 position and time sentences: GGA, RMC, ZDA and GSA, into the value
// types of calib/imu/geotagger_stream.h (degrees for lat/lon, metres, m/s, radians).
//
// Each decoder takes a framed sentence of its type (any talker) and throws NmeaFieldError for a
// field it cannot trust. Empty fields stay missing (NaN or -1). GGA's altitude is above the geoid;
// the ellipsoidal height is altitude + geoid separation when both are given, else NaN.
// Times carry the time of day only; RMC and ZDA also set their date.
#pragma once

#include "calib/imu/geotagger_stream.h"
#include "io/nmea/nmea_sentence.h"

namespace boresight {

// $--GGA,time,lat,N/S,lon,E/W,quality,sats,hdop,alt,M,separation,M,dgps age,station
GeotaggerFix DecodeGga(const NmeaSentence& sentence, int line);

// $--RMC,time,status,lat,N/S,lon,E/W,speed knots,course true,ddmmyy,variation,E/W[,mode]
GeotaggerFix DecodeRmc(const NmeaSentence& sentence, int line);

// $--ZDA,time,day,month,year,zone hours,zone minutes
GeotaggerZda DecodeZda(const NmeaSentence& sentence, int line);

// $--GSA,A/M,fix dimension,12 satellite ids,pdop,hdop,vdop[,system id]
GeotaggerDop DecodeGsa(const NmeaSentence& sentence, int line);

}  // namespace boresight
