#include "io/dataflash/dataflash_writer.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>

#include "io/dataflash/dataflash_encoder.h"

namespace boresight {
namespace {

using dataflash::DataflashEncoder;

// The writer's message ids.
enum Type : std::uint8_t {
  kParm = 32,
  kGps = 33,
  kGpa = 34,
  kCam = 35,
  kTrig = 36,
  kAtt = 37,
  kMag = 38,
  kFmtu = 39,
  kUnit = 40,
  kMult = 41,
  kImu = 130,
};

struct Definition {
  std::uint8_t type;
  const char* name;
  const char* format;
  const char* columns;
  const char* units;
  const char* multipliers;
};

// As ArduPilot 4.x defines them (AP_Logger, AP_InertialSensor, AP_GPS, AP_AHRS, AP_Camera).
constexpr Definition kDefinitions[] = {
    {kUnit, "UNIT", "QbZ", "TimeUS,Id,Label", "s--", "F--"},
    {kFmtu, "FMTU", "QBNN", "TimeUS,FmtType,UnitIds,MultIds", "s---", "F---"},
    {kMult, "MULT", "Qbd", "TimeUS,Id,Mult", "s--", "F--"},
    {kParm, "PARM", "QNff", "TimeUS,Name,Value,Default", "s---", "F---"},
    {kImu, "IMU", "QBffffffIIfBBHH", "TimeUS,I,GyrX,GyrY,GyrZ,AccX,AccY,AccZ,EG,EA,T,GH,AH,GHz,AHz",
     "s#EEEooo--O--zz", "F-000000-----00"},
    {kGps, "GPS", "QBBIHBcLLeffffB",
     "TimeUS,I,Status,GMS,GWk,NSats,HDop,Lat,Lng,Alt,Spd,GCrs,VZ,Yaw,U", "s#-s-S-DUmnhnh-",
     "F--C-0BGGB000--"},
    {kGpa, "GPA", "QBCCCCfBIHeHH",
     "TimeUS,I,VDop,HAcc,VAcc,SAcc,YAcc,VV,SMS,Delta,AEl,RTCMFU,RTCMFD", "s#-mmnd-ssm--",
     "F-BBBB0-CCB--"},
    {kMag, "MAG", "QBhhhhhhhhhBI", "TimeUS,I,MagX,MagY,MagZ,OfsX,OfsY,OfsZ,MOX,MOY,MOZ,Health,S",
     "s#GGGGGGGGG-s", "F-CCCCCCCCC-F"},
    {kAtt, "ATT", "QffffffB", "TimeUS,DesRoll,Roll,DesPitch,Pitch,DesYaw,Yaw,AEKF", "sddddhh-",
     "F000000-"},
    {kCam, "CAM", "QBHIHLLeeefff", "TimeUS,I,Img,GPSTime,GPSWeek,Lat,Lng,Alt,RelAlt,GPSAlt,R,P,Y",
     "s#---DUmmmddd", "F----GGBBB000"},
    {kTrig, "TRIG", "QBHIHLLeeefff", "TimeUS,I,Img,GPSTime,GPSWeek,Lat,Lng,Alt,RelAlt,GPSAlt,R,P,Y",
     "s#---DUmmmddd", "F----GGBBB000"},
};

struct UnitLabel {
  char id;
  const char* label;
};

// ArduPilot's unit table, the entries the definitions above use.
constexpr UnitLabel kUnits[] = {
    {'-', ""},
    {'#', "instance"},
    {'s', "s"},
    {'E', "rad/s"},
    {'o', "m/s/s"},
    {'O', "degC"},
    {'z', "Hz"},
    {'S', "satellites"},
    {'D', "deglatitude"},
    {'U', "deglongitude"},
    {'m', "m"},
    {'n', "m/s"},
    {'h', "degheading"},
    {'d', "deg"},
    {'G', "Gauss"},
};

struct MultValue {
  char id;
  double value;
};

constexpr MultValue kMultipliers[] = {
    {'-', 0.0}, {'0', 1.0}, {'B', 1e-2}, {'C', 1e-3}, {'F', 1e-6}, {'G', 1e-7},
};

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

double TimeUs(double t_s) {
  if (!std::isfinite(t_s) || t_s < 0.0) {
    throw std::invalid_argument("DataFlash writer: time " + std::to_string(t_s) +
                                " s must be finite and not negative");
  }
  return std::nearbyint(t_s * 1e6);
}

double Wrap360(double angle_deg) {
  double wrapped = std::fmod(angle_deg, 360.0);
  if (wrapped < 0.0) {
    wrapped += 360.0;
  }
  return wrapped >= 360.0 ? 0.0 : wrapped;
}

// A sigma in metres as the raw centimetres of a 'C' field: 0 = unknown, capped at 655.35 m.
std::int64_t SigmaRawCm(double sigma_m) {
  if (!std::isfinite(sigma_m) || sigma_m <= 0.0) {
    return 0;
  }
  return std::min<std::int64_t>(65535, std::llround(sigma_m * 100.0));
}

enum class Kind : std::uint8_t { kImu, kMag, kAtt, kGnss, kTrigger };

struct Event {
  double t_s;
  Kind kind;
  std::size_t index;
};

void CheckOptions(const DataflashWriteOptions& options) {
  if (!std::isfinite(options.gnss_latency_s) || options.gnss_latency_s < 0.0) {
    throw std::invalid_argument("DataflashWriteOptions.gnss_latency_s must be >= 0");
  }
  if (!std::isfinite(options.imu_rate_hz) || options.imu_rate_hz < 0.0) {
    throw std::invalid_argument("DataflashWriteOptions.imu_rate_hz must be >= 0");
  }
  if (!std::isfinite(options.imu_temperature_degc)) {
    throw std::invalid_argument("DataflashWriteOptions.imu_temperature_degc must be finite");
  }
}

void WriteHeader(const SensorLog& log, DataflashEncoder* e) {
  e->WriteFmtOfFmt();
  for (const Definition& d : kDefinitions) {
    e->Define(d.type, d.name, d.format, d.columns);
  }
  for (const UnitLabel& unit : kUnits) {
    e->Begin(kUnit).Number(0).Number(unit.id).Text(unit.label).Finish();
  }
  for (const MultValue& mult : kMultipliers) {
    e->Begin(kMult).Number(0).Number(mult.id).Number(mult.value).Finish();
  }
  for (const Definition& d : kDefinitions) {
    e->Begin(kFmtu).Number(0).Number(d.type).Text(d.units).Text(d.multipliers).Finish();
  }
  for (const auto& [name, value] : log.parameters) {
    if (name.empty() || name.size() > 16) {
      throw std::invalid_argument("DataFlash writer: parameter name '" + name +
                                  "' must have 1 to 16 characters");
    }
    e->Begin(kParm).Number(0).Text(name).Number(value).Number(value).Finish();
  }
}

void WriteImu(const ImuSample& s, const DataflashWriteOptions& options, DataflashEncoder* e) {
  e->Begin(kImu)
      .Number(TimeUs(s.t_log_s))
      .Number(s.instance)
      .Number(s.gyro_in_imu_rad_s.x())
      .Number(s.gyro_in_imu_rad_s.y())
      .Number(s.gyro_in_imu_rad_s.z())
      .Number(s.accel_in_imu_m_s2.x())
      .Number(s.accel_in_imu_m_s2.y())
      .Number(s.accel_in_imu_m_s2.z())
      .Number(0)
      .Number(0)
      .Number(options.imu_temperature_degc)
      .Number(1)
      .Number(1)
      .Number(options.imu_rate_hz)
      .Number(options.imu_rate_hz)
      .Finish();
}

void WriteMag(const MagSample& s, DataflashEncoder* e) {
  const double time_us = TimeUs(s.t_log_s);
  e->Begin(kMag)
      .Number(time_us)
      .Number(s.instance)
      .Number(s.mag_in_imu_gauss.x() * 1000.0)
      .Number(s.mag_in_imu_gauss.y() * 1000.0)
      .Number(s.mag_in_imu_gauss.z() * 1000.0)
      .Number(0)
      .Number(0)
      .Number(0)
      .Number(0)
      .Number(0)
      .Number(0)
      .Number(1)
      .Raw(static_cast<std::int64_t>(std::fmod(time_us, 4294967296.0)))
      .Finish();
}

void WriteAtt(const OnboardAttitudeSample& s, DataflashEncoder* e) {
  const double roll_deg = s.ned_from_imu.roll_rad * kDegPerRad;
  const double pitch_deg = s.ned_from_imu.pitch_rad * kDegPerRad;
  const double yaw_deg = Wrap360(s.ned_from_imu.yaw_rad * kDegPerRad);
  e->Begin(kAtt)
      .Number(TimeUs(s.t_log_s))
      .Number(roll_deg)
      .Number(roll_deg)
      .Number(pitch_deg)
      .Number(pitch_deg)
      .Number(yaw_deg)
      .Number(yaw_deg)
      .Number(3)
      .Finish();
}

void WriteGnss(const GnssSample& s, const DataflashWriteOptions& options, DataflashEncoder* e) {
  const double logged_us = TimeUs(s.t_log_s + options.gnss_latency_s);
  const bool has_time = s.gps_week >= 0;
  e->Begin(kGps)
      .Number(logged_us)
      .Number(s.instance)
      .Number(s.fix_type)
      .Number(has_time ? std::nearbyint(s.gps_tow_s * 1000.0) : 0.0)
      .Number(has_time ? s.gps_week : 0)
      .Number(s.num_satellites)
      .Number(std::isfinite(s.hdop) ? s.hdop : 0.0)
      .Number(s.lat_deg)
      .Number(s.lon_deg)
      .Number(s.h_msl_m)
      .Number(s.ground_speed_m_s)
      .Number(Wrap360(s.course_over_ground_rad * kDegPerRad))
      .Number(s.velocity_in_ned_m_s.z())
      .Number(0)
      .Number(1)
      .Finish();
  DataflashEncoder::Record gpa = e->Begin(kGpa);
  gpa.Number(logged_us)
      .Number(s.instance)
      .Number(0)
      .Raw(SigmaRawCm(s.h_sigma_m))
      .Raw(SigmaRawCm(s.v_sigma_m))
      .Number(0)
      .Number(0)
      .Number(1)
      .Number(std::nearbyint(TimeUs(s.t_log_s) / 1000.0))
      .Number(0);
  if (std::isfinite(s.h_ellipsoid_m)) {
    gpa.Number(s.h_ellipsoid_m);
  } else {
    gpa.Raw(std::numeric_limits<std::int32_t>::min());
  }
  gpa.Number(0).Number(0).Finish();
}

void WriteTrigger(const TriggerEvent& s, DataflashEncoder* e) {
  e->Begin(s.source == "TRIG" ? kTrig : kCam)
      .Number(TimeUs(s.t_log_s))
      .Number(s.instance)
      .Number(s.sequence < 0 ? 0 : s.sequence)
      .Number(0)
      .Number(0)
      .Number(0)
      .Number(0)
      .Number(0)
      .Number(0)
      .Number(0)
      .Number(0)
      .Number(0)
      .Number(0)
      .Finish();
}

}  // namespace

std::vector<std::uint8_t> WriteDataflashBytes(const SensorLog& log,
                                              const DataflashWriteOptions& options) {
  CheckOptions(options);
  std::vector<Event> events;
  events.reserve(log.imu.size() + log.mag.size() + log.onboard_attitude.size() + log.gnss.size() +
                 log.triggers.size());
  for (std::size_t i = 0; i < log.imu.size(); ++i) {
    events.push_back({log.imu[i].t_log_s, Kind::kImu, i});
  }
  for (std::size_t i = 0; i < log.mag.size(); ++i) {
    events.push_back({log.mag[i].t_log_s, Kind::kMag, i});
  }
  for (std::size_t i = 0; i < log.onboard_attitude.size(); ++i) {
    events.push_back({log.onboard_attitude[i].t_log_s, Kind::kAtt, i});
  }
  for (std::size_t i = 0; i < log.gnss.size(); ++i) {
    events.push_back({log.gnss[i].t_log_s + options.gnss_latency_s, Kind::kGnss, i});
  }
  for (std::size_t i = 0; i < log.triggers.size(); ++i) {
    events.push_back({log.triggers[i].t_log_s, Kind::kTrigger, i});
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const Event& a, const Event& b) { return a.t_s < b.t_s; });

  std::vector<std::uint8_t> bytes;
  bytes.reserve(events.size() * 60 + 4096);
  DataflashEncoder encoder(&bytes);
  WriteHeader(log, &encoder);
  for (const Event& event : events) {
    switch (event.kind) {
      case Kind::kImu:
        WriteImu(log.imu[event.index], options, &encoder);
        break;
      case Kind::kMag:
        WriteMag(log.mag[event.index], &encoder);
        break;
      case Kind::kAtt:
        WriteAtt(log.onboard_attitude[event.index], &encoder);
        break;
      case Kind::kGnss:
        WriteGnss(log.gnss[event.index], options, &encoder);
        break;
      case Kind::kTrigger:
        WriteTrigger(log.triggers[event.index], &encoder);
        break;
    }
  }
  return bytes;
}

void WriteDataflash(const SensorLog& log, std::ostream& out, const DataflashWriteOptions& options) {
  const std::vector<std::uint8_t> bytes = WriteDataflashBytes(log, options);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    throw std::runtime_error("DataFlash writer: the output stream failed");
  }
}

}  // namespace boresight
