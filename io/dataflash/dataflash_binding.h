// Which DataFlash messages the reader uses and where their columns are: a MessageBinding per
// message type, built from the type's FMT definition alone (column names, never fixed layouts).
//
// Messages and the columns bound (alternatives of older ArduCopter 3.2 layouts in brackets):
//   IMU, IMU2, IMU3   TimeUS [TimeMS], I, GyrX..Z (rad/s), AccX..Z (m/s^2), imu frame (FRD)
//   GYR, ACC [GYR1.., ACC1..]   TimeUS, I, SampleUS, GyrX..Z or AccX..Z
//   GPS, GPS2         TimeUS [T, ms], I, Status, GMS [TimeMS when T exists], GWk [Week], NSats,
//                     HDop, Lat, Lng, Alt (m above mean sea level), Spd (m/s), GCrs (deg), VZ (m/s)
//   GPA, GPA2         TimeUS, I, HAcc, VAcc (m), SMS (ms, sample time), AEl (m above the ellipsoid)
//   MAG, MAG2, MAG3   TimeUS [TimeMS], I, MagX..Z (stored milligauss, delivered in gauss)
//   ATT               TimeUS [TimeMS], Roll, Pitch, Yaw (degrees)
//   CAM, TRIG         TimeUS [TimeMS; none: GPSTime, GPSWeek], Img; never their attitude/position
//   PARM              Name, Value
//   FMTU, UNIT, MULT  the unit and multiplier tables (FMTU multipliers are only checked)
// The instance comes from an `I` or `Instance` column, else from the name (IMU2 -> 1, GYR1 -> 0).
// Every bound slot's unit_factor turns the stored unit into the unit listed above (seconds for
// every clock column).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "io/dataflash/dataflash_format.h"
#include "io/dataflash/dataflash_record.h"

namespace boresight::dataflash {

enum class MessageKind : std::uint8_t {
  kOther,  // not used by the reader (counted only)
  kImu,
  kGyr,
  kAcc,
  kGps,
  kGpa,
  kMag,
  kAtt,
  kCam,
  kTrig,
  kParm,
  kFmtu,
  kUnit,
  kMult,
};

// The columns a binding can name. Not every kind uses every role.
enum class Role : std::uint8_t {
  kTime,        // logger clock, s
  kInstance,    // sensor instance
  kSampleTime,  // GYR/ACC SampleUS, GPA SMS, s (logger clock)
  kX,           // GyrX (IMU, GYR), AccX (ACC), MagX (MAG)
  kY,
  kZ,
  kX2,  // AccX of IMU
  kY2,
  kZ2,
  kStatus,   // GPS fix status
  kGpsTow,   // GPS time of week, s (GPS GMS, CAM GPSTime)
  kGpsWeek,  // GPS week
  kNumSats,
  kHdop,
  kLat,           // deg
  kLon,           // deg
  kAlt,           // m above mean sea level
  kSpeed,         // m/s
  kCourse,        // deg
  kVelocityDown,  // m/s
  kHAccuracy,     // m
  kVAccuracy,     // m
  kAltEllipsoid,  // m
  kRoll,          // deg
  kPitch,         // deg
  kYaw,           // deg
  kImageNumber,
  kName,     // PARM Name, UNIT/MULT Id
  kValue,    // PARM Value, FMTU FmtType, MULT Mult, UNIT Label
  kUnitIds,  // FMTU UnitIds
  kMultIds,  // FMTU MultIds
  kCount,
};

inline constexpr int kRoleCount = static_cast<int>(Role::kCount);

// Column name of a role as the reader reports it in messages ("GyrX", "Lat", ...).
const char* RoleName(Role role);

struct MessageBinding {
  MessageKind kind = MessageKind::kOther;
  int name_instance = 0;  // instance implied by the message name (IMU2 -> 1)
  std::array<FieldSlot, kRoleCount> slots{};
  // When a message the reader knows by name lacks a required column: why it is not used (kind is
  // then kOther). Empty otherwise.
  std::string unused_reason;

  [[nodiscard]] const FieldSlot& slot(Role role) const {
    return slots[static_cast<std::size_t>(role)];
  }
};

// Binds the columns of `format` by name.
MessageBinding BindMessage(const MessageFormat& format);

}  // namespace boresight::dataflash
