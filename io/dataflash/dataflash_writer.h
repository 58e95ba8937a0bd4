// Writer of ArduPilot DataFlash binary logs from a SensorLog, with the messages as ArduPilot 4.x
// defines them (libraries/*/LogStructure.h): FMT, UNIT, MULT, FMTU, PARM, IMU, GPS, GPA, MAG,
// ATT, CAM and TRIG, each with its FMT definition, its units and multipliers (FMTU), records in
// time order. Message type ids are the writer's own (ids are local to every log; readers go by
// name).
//
// What each SensorLog field becomes, and its quantisation (what a write -> read round trip keeps):
//   every t_log_s         TimeUS = round(t_log_s * 1e6): 1 us
//   ImuSample             IMU (QBffffffIIfBBHH): gyro rad/s and specific force m/s^2 as float32,
//                         instance in I (0-255); EG = EA = 0, GH = AH = 1, T and GHz/AHz from
//                         options
//   GnssSample            GPS (QBBIHBcLLeffffB): Status = fix_type, GMS = round(gps_tow_s * 1000)
//   ms,
//                         GWk (0 when gps_week < 0), NSats, HDop 0.01 (NaN written as 0),
//                         Lat/Lng 1e-7 deg, Alt = h_msl_m in cm, Spd = ground_speed_m_s, GCrs =
//                         course in degrees [0, 360), VZ = velocity_in_ned_m_s.z (down), float32;
//                         GPS.TimeUS = t_log_s + gnss_latency_s.
//                         GPA (QBCCCCfBIHeHH), same TimeUS: HAcc/VAcc = h_sigma_m/v_sigma_m in cm
//                         (NaN written as 0 = unknown, capped at 655.35 m), SMS = t_log_s in ms
//                         (the sample time: 1 ms), AEl = h_ellipsoid_m in cm (NaN: INT32_MIN).
//   MagSample             MAG (QBhhhhhhhhhBI): mag_in_imu_gauss in whole milligauss (int16,
//                         |B| < 32.767 gauss); offsets 0, Health 1, S = TimeUS mod 2^32.
//   OnboardAttitudeSample ATT (QffffffB): Roll, Pitch, Yaw (yaw in [0, 360)) in float32 degrees;
//                         the desired angles repeat them; AEKF = 3.
//   TriggerEvent          TRIG when source is "TRIG", else CAM (QBHIHLLeeefff): TimeUS, Img =
//                         sequence (-1 written as 0, at most 65535); GPS time, position and
//                         attitude are written as 0 (readers must never use them). `image` is
//                         not stored.
//   parameters            PARM (QNff) at TimeUS 0, Value and Default = the value as float32;
//                         names of at most 16 characters.
// Throws std::invalid_argument for a negative or non-finite time, a too long parameter name or
// bad options, and std::out_of_range for a value that does not fit its field.
#pragma once

#include <cstdint>
#include <ostream>
#include <vector>

#include "calib/imu/sensor_log.h"

namespace boresight {

struct DataflashWriteOptions {
  // GPS and GPA records are logged this long after the GNSS sample time (s, >= 0); GPA.SMS keeps
  // the sample time itself.
  double gnss_latency_s = 0.0;
  // Written into IMU.GHz and IMU.AHz (Hz).
  double imu_rate_hz = 200.0;
  // Written into IMU.T (degrees Celsius).
  double imu_temperature_degc = 25.0;
};

// The whole log as bytes.
std::vector<std::uint8_t> WriteDataflashBytes(const SensorLog& log,
                                              const DataflashWriteOptions& options = {});
// Writes the whole log to `out` (opened in binary mode). Throws std::runtime_error when the
// stream fails.
void WriteDataflash(const SensorLog& log, std::ostream& out,
                    const DataflashWriteOptions& options = {});

}  // namespace boresight
