// Decoders of the NMEA 0183 attitude and heading sentences into GeotaggerAttitude (radians):
//   $PTNTHPR,heading,hs,pitch,ps,roll,rs          True North / Honeywell compasses, Solmeta;
//                                                 statuses L M N O P C; no time field.
//   $PASHR,hhmmss.sss,heading,T,roll,pitch,heave,roll sigma,pitch sigma,heading sigma,aiding,imu
//                                                 the time-bearing attitude PASHR (OxTS, RT300).
//   $--HDT,heading,T   $--HDM,heading,M   $--HDG,sensor heading,deviation,E/W,variation,E/W
// Another Ashtech PASHR family (`$PASHR,POS,...`, `$PASHR,ATT,...`) puts a word in field 1:
// IsAttitudePashr tells the two apart. Each decoder throws NmeaFieldError for a field it cannot
// trust; empty fields stay NaN. Heading is wrapped to [0, 2 pi).
#pragma once

#include "calib/imu/geotagger_stream.h"
#include "io/nmea/nmea_sentence.h"

namespace boresight {

// True when field 1 of a PASHR sentence is a UTC time (digits and a point): the attitude variant.
bool IsAttitudePashr(const NmeaSentence& sentence);

GeotaggerAttitude DecodePtnthpr(const NmeaSentence& sentence, int line);
GeotaggerAttitude DecodePashr(const NmeaSentence& sentence, int line);  // IsAttitudePashr only
GeotaggerAttitude DecodeHdt(const NmeaSentence& sentence, int line);
GeotaggerAttitude DecodeHdm(const NmeaSentence& sentence, int line);
GeotaggerAttitude DecodeHdg(const NmeaSentence& sentence, int line);

}  // namespace boresight
