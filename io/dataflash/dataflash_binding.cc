#include "io/dataflash/dataflash_binding.h"

#include <initializer_list>
#include <string_view>

namespace boresight::dataflash {

const char* RoleName(Role role) {
  static constexpr std::array<const char*, kRoleCount> kNames = {
      "time",  "instance", "sample time", "x",        "y",     "z",       "x2",     "y2",
      "z2",    "Status",   "GPS time",    "GPS week", "NSats", "HDop",    "Lat",    "Lng",
      "Alt",   "Spd",      "GCrs",        "VZ",       "HAcc",  "VAcc",    "AEl",    "Roll",
      "Pitch", "Yaw",      "Img",         "Name",     "Value", "UnitIds", "MultIds"};
  return kNames[static_cast<std::size_t>(role)];
}

namespace {

struct NameKind {
  std::string_view base;
  MessageKind kind;
};

constexpr std::array<NameKind, 13> kKnownNames = {{
    {"IMU", MessageKind::kImu},
    {"GYR", MessageKind::kGyr},
    {"ACC", MessageKind::kAcc},
    {"GPS", MessageKind::kGps},
    {"GPA", MessageKind::kGpa},
    {"MAG", MessageKind::kMag},
    {"ATT", MessageKind::kAtt},
    {"CAM", MessageKind::kCam},
    {"TRIG", MessageKind::kTrig},
    {"PARM", MessageKind::kParm},
    {"FMTU", MessageKind::kFmtu},
    {"UNIT", MessageKind::kUnit},
    {"MULT", MessageKind::kMult},
}};

// Kind and instance from the name; kOther when the reader does not use the message.
MessageKind KindFromName(std::string_view name, int* instance) {
  *instance = 0;
  for (const NameKind& known : kKnownNames) {
    if (name == known.base) {
      return known.kind;
    }
    const bool sensor = known.kind == MessageKind::kImu || known.kind == MessageKind::kGyr ||
                        known.kind == MessageKind::kAcc || known.kind == MessageKind::kGps ||
                        known.kind == MessageKind::kGpa || known.kind == MessageKind::kMag;
    if (sensor && name.size() == known.base.size() + 1 &&
        name.substr(0, known.base.size()) == known.base) {
      const char digit = name.back();
      if (digit >= '1' && digit <= '9') {
        // IMU2 is the second IMU (the bare name is the first); raw-sensor logs of ArduPilot 3.x
        // number from one (GYR1 is the first gyro).
        *instance = digit - '1';
        return known.kind;
      }
    }
  }
  return MessageKind::kOther;
}

class Binder {
 public:
  Binder(const MessageFormat& format, MessageBinding* binding)
      : format_(format), binding_(binding) {}

  // Binds the first of `names` that exists; returns whether one did.
  bool Bind(Role role, std::initializer_list<std::string_view> names, double unit_factor) {
    for (std::string_view name : names) {
      const int index = format_.FindColumn(name);
      if (index >= 0) {
        binding_->slots[static_cast<std::size_t>(role)] = MakeSlot(format_, index, unit_factor);
        return true;
      }
    }
    return false;
  }

  bool Has(std::string_view name) const { return format_.FindColumn(name) >= 0; }

  // Records that `column` is missing; returns false for chaining.
  bool Missing(std::string_view column) {
    if (missing_.empty()) {
      missing_ = std::string(column);
    } else {
      missing_ += ", ";
      missing_ += column;
    }
    return false;
  }

  const std::string& missing() const { return missing_; }

  // The logger clock: TimeUS, else TimeMS.
  bool BindTime() {
    return Bind(Role::kTime, {"TimeUS"}, 1e-6) || Bind(Role::kTime, {"TimeMS"}, 1e-3);
  }

  void Require(Role role, std::initializer_list<std::string_view> names, double unit_factor) {
    if (!Bind(role, names, unit_factor)) {
      Missing(*names.begin());
    }
  }

 private:
  const MessageFormat& format_;
  MessageBinding* binding_;
  std::string missing_;
};

}  // namespace

MessageBinding BindMessage(const MessageFormat& format) {
  MessageBinding binding;
  int name_instance = 0;
  const MessageKind kind = KindFromName(format.name, &name_instance);
  if (kind == MessageKind::kOther) {
    return binding;
  }
  binding.name_instance = name_instance;
  Binder b(format, &binding);
  b.Bind(Role::kInstance, {"I", "Instance"}, 1.0);
  switch (kind) {
    case MessageKind::kImu:
      if (!b.BindTime()) b.Missing("TimeUS");
      b.Require(Role::kX, {"GyrX"}, 1.0);
      b.Require(Role::kY, {"GyrY"}, 1.0);
      b.Require(Role::kZ, {"GyrZ"}, 1.0);
      b.Require(Role::kX2, {"AccX"}, 1.0);
      b.Require(Role::kY2, {"AccY"}, 1.0);
      b.Require(Role::kZ2, {"AccZ"}, 1.0);
      break;
    case MessageKind::kGyr:
    case MessageKind::kAcc: {
      const bool gyr = kind == MessageKind::kGyr;
      if (!b.BindTime()) b.Missing("TimeUS");
      b.Bind(Role::kSampleTime, {"SampleUS"}, 1e-6);
      b.Require(Role::kX, {gyr ? "GyrX" : "AccX"}, 1.0);
      b.Require(Role::kY, {gyr ? "GyrY" : "AccY"}, 1.0);
      b.Require(Role::kZ, {gyr ? "GyrZ" : "AccZ"}, 1.0);
      break;
    }
    case MessageKind::kGps: {
      const bool old_layout = !b.Has("TimeUS") && b.Has("T") && b.Has("TimeMS");
      if (old_layout) {
        // ArduCopter 3.2: TimeMS is the GPS time of week, T the logger clock in milliseconds.
        b.Bind(Role::kTime, {"T"}, 1e-3);
        b.Bind(Role::kGpsTow, {"TimeMS"}, 1e-3);
      } else {
        if (!b.BindTime()) b.Missing("TimeUS");
        b.Bind(Role::kGpsTow, {"GMS"}, 1e-3);
      }
      b.Bind(Role::kGpsWeek, {"GWk", "Week"}, 1.0);
      b.Bind(Role::kStatus, {"Status"}, 1.0);
      b.Bind(Role::kNumSats, {"NSats"}, 1.0);
      b.Bind(Role::kHdop, {"HDop"}, 1.0);
      b.Require(Role::kLat, {"Lat"}, 1.0);
      b.Require(Role::kLon, {"Lng", "Lon"}, 1.0);
      b.Require(Role::kAlt, {"Alt"}, 1.0);
      b.Bind(Role::kSpeed, {"Spd"}, 1.0);
      b.Bind(Role::kCourse, {"GCrs"}, 1.0);
      b.Bind(Role::kVelocityDown, {"VZ"}, 1.0);
      break;
    }
    case MessageKind::kGpa:
      if (!b.BindTime()) b.Missing("TimeUS");
      b.Bind(Role::kHAccuracy, {"HAcc"}, 1.0);
      b.Bind(Role::kVAccuracy, {"VAcc"}, 1.0);
      b.Bind(Role::kSampleTime, {"SMS"}, 1e-3);
      b.Bind(Role::kAltEllipsoid, {"AEl"}, 1.0);
      break;
    case MessageKind::kMag:
      if (!b.BindTime()) b.Missing("TimeUS");
      b.Require(Role::kX, {"MagX"}, 1e-3);
      b.Require(Role::kY, {"MagY"}, 1e-3);
      b.Require(Role::kZ, {"MagZ"}, 1e-3);
      break;
    case MessageKind::kAtt:
      if (!b.BindTime()) b.Missing("TimeUS");
      b.Require(Role::kRoll, {"Roll"}, 1.0);
      b.Require(Role::kPitch, {"Pitch"}, 1.0);
      b.Require(Role::kYaw, {"Yaw"}, 1.0);
      break;
    case MessageKind::kCam:
    case MessageKind::kTrig:
      b.Bind(Role::kImageNumber, {"Img"}, 1.0);
      b.Bind(Role::kGpsTow, {"GPSTime"}, 1e-3);
      b.Bind(Role::kGpsWeek, {"GPSWeek"}, 1.0);
      if (!b.BindTime() &&
          !(binding.slot(Role::kGpsTow).present() && binding.slot(Role::kGpsWeek).present())) {
        b.Missing("TimeUS (or GPSTime and GPSWeek)");
      }
      break;
    case MessageKind::kParm:
      b.Bind(Role::kTime, {"TimeUS"}, 1e-6);
      b.Require(Role::kName, {"Name"}, 1.0);
      b.Require(Role::kValue, {"Value"}, 1.0);
      break;
    case MessageKind::kFmtu:
      b.Require(Role::kValue, {"FmtType"}, 1.0);
      b.Require(Role::kUnitIds, {"UnitIds"}, 1.0);
      b.Require(Role::kMultIds, {"MultIds"}, 1.0);
      break;
    case MessageKind::kUnit:
      b.Require(Role::kName, {"Id"}, 1.0);
      b.Require(Role::kValue, {"Label"}, 1.0);
      break;
    case MessageKind::kMult:
      b.Require(Role::kName, {"Id"}, 1.0);
      b.Require(Role::kValue, {"Mult"}, 1.0);
      break;
    case MessageKind::kOther:
      break;
  }
  if (!b.missing().empty()) {
    binding = MessageBinding();
    binding.unused_reason = "message " + format.name + " (format '" + format.format +
                            "') lacks the column(s) " + b.missing() + ": its records are not used";
    return binding;
  }
  binding.kind = kind;
  return binding;
}

}  // namespace boresight::dataflash
