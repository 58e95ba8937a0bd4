#include "io/dataflash/dataflash_assembler.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "io/number_text.h"

namespace boresight {

void CheckDataflashReadOptions(const DataflashReadOptions& options) {
  if (!(options.max_raw_imu_gap_s > 0.0) || !std::isfinite(options.max_raw_imu_gap_s)) {
    throw std::invalid_argument("DataflashReadOptions.max_raw_imu_gap_s must be positive, got " +
                                FormatDouble(options.max_raw_imu_gap_s));
  }
  if (options.max_listed_warnings < 0) {
    throw std::invalid_argument("DataflashReadOptions.max_listed_warnings must not be negative");
  }
}

namespace dataflash {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kSecondsPerWeek = 604800.0;
// GPA.AEl holds INT32_MIN (in metres after the x0.01 of 'e') when the receiver gives no height.
constexpr double kUnknownEllipsoidHeightM = -21474836.0;

const char* KindSource(MessageKind kind) { return kind == MessageKind::kTrig ? "TRIG" : "CAM"; }

bool SameDefinition(const MessageFormat& a, const MessageFormat& b) {
  return a.name == b.name && a.format == b.format && a.columns == b.columns &&
         a.length_bytes == b.length_bytes;
}

// The id character of a UNIT or MULT record ('b' field: the character code; text: the character).
char IdCharacter(const RecordFields& f, const FieldSlot& slot) {
  const std::string_view text = f.Text(slot);
  if (text.size() == 1 && (text[0] < '0' || text[0] > '9')) {
    return text[0];
  }
  const double code = f.Number(slot);
  return std::isfinite(code) ? static_cast<char>(static_cast<int>(code)) : '\0';
}

}  // namespace

DataflashAssembler::DataflashAssembler(std::string source, const DataflashReadOptions& options)
    : source_(std::move(source)), options_(options) {
  CheckDataflashReadOptions(options);
  log_.report.source = source_;
  formats_[kFmtType] = FmtFormat();
  defined_[kFmtType] = true;
  lengths_[kFmtType] = kFmtLengthBytes;
  type_of_name_["FMT"] = kFmtType;
}

const MessageFormat* DataflashAssembler::format(std::uint8_t type) const {
  return defined_[type] ? &formats_[type] : nullptr;
}

int DataflashAssembler::TypeOfName(std::string_view name) const {
  const auto it = type_of_name_.find(name);
  return it == type_of_name_.end() ? -1 : it->second;
}

void DataflashAssembler::Warn(const RecordLocation& where, const std::string& text) {
  ++warning_count_;
  if (static_cast<std::int64_t>(log_.report.warnings.size()) >= options_.max_listed_warnings) {
    return;
  }
  std::string line = source_;
  if (where.line > 0) {
    line += ':' + std::to_string(where.line);
  } else if (where.offset_bytes >= 0) {
    line += ": offset " + std::to_string(where.offset_bytes);
  }
  line += ": ";
  line += text;
  log_.report.warnings.push_back(std::move(line));
}

void DataflashAssembler::RejectRecord(const RecordLocation& where, const std::string& text) {
  ++log_.report.bad_records;
  Warn(where, text);
}

void DataflashAssembler::FlushCounts(std::uint8_t type) {
  if (counts_[type] > 0) {
    log_.report.messages_by_name[formats_[type].name] += counts_[type];
    log_.report.records_read += counts_[type];
    counts_[type] = 0;
  }
}

void DataflashAssembler::DefineFormat(std::uint8_t type, int length_bytes, std::string_view name,
                                      std::string_view format, std::string_view columns,
                                      const RecordLocation& where) {
  ++counts_[kFmtType];
  std::string reason;
  std::optional<MessageFormat> definition =
      MakeMessageFormat(type, length_bytes, name, format, columns, &reason);
  const std::string what = "FMT for type " + std::to_string(type) + " (" + std::string(name) + ")";
  if (!definition) {
    RejectRecord(where, what + ": " + reason + "; the definition is not used" +
                            (defined_[type] ? " (the earlier one stays)" : ""));
    return;
  }
  if (type == kFmtType) {
    if (!SameDefinition(*definition, FmtFormat()) &&
        !(definition->name == "FMT" && definition->format == "BBnNZ")) {
      RejectRecord(where, what + ": FMT itself cannot be redefined; ignored");
    }
    return;
  }
  if (defined_[type]) {
    if (SameDefinition(*definition, formats_[type])) {
      return;  // the same definition again (logs repeat FMT records); nothing changes
    }
    const MessageFormat& old = formats_[type];
    Warn(where, "FMT redefines type " + std::to_string(type) + ": was " + old.name + " '" +
                    old.format + "' (" + std::to_string(old.length_bytes) + " bytes), now " +
                    definition->name + " '" + definition->format + "' (" +
                    std::to_string(definition->length_bytes) +
                    " bytes); later records use the new definition");
    FlushCounts(type);
    const auto it = type_of_name_.find(old.name);
    if (it != type_of_name_.end() && it->second == type) {
      type_of_name_.erase(it);
    }
  }
  formats_[type] = std::move(*definition);
  bindings_[type] = BindMessage(formats_[type]);
  defined_[type] = true;
  lengths_[type] = length_bytes;
  type_of_name_[formats_[type].name] = type;
  if (!bindings_[type].unused_reason.empty()) {
    Warn(where, bindings_[type].unused_reason);
  }
  if (bindings_[type].kind == MessageKind::kImu && where.offset_bytes >= 0 &&
      binary_input_bytes_ > where.offset_bytes) {
    // At most this many IMU records fit into the rest of the input; reserving address space for
    // them spares the copies of a growing vector (pages not written to are never touched).
    log_.imu.reserve(
        log_.imu.size() +
        static_cast<std::size_t>((binary_input_bytes_ - where.offset_bytes) / length_bytes));
  }
}

int DataflashAssembler::InstanceOf(const MessageBinding& b, const RecordFields& f) const {
  const FieldSlot& slot = b.slot(Role::kInstance);
  if (!slot.present()) {
    return b.name_instance;
  }
  const double value = f.Number(slot);
  return std::isfinite(value) && value >= 0.0 && value < 256.0 ? static_cast<int>(value)
                                                               : b.name_instance;
}

void DataflashAssembler::RejectNonFinite(std::uint8_t type, const MessageBinding& b,
                                         const RecordFields& f, std::initializer_list<Role> roles,
                                         const RecordLocation& where) {
  std::string columns;
  for (Role role : roles) {
    const FieldSlot& slot = b.slot(role);
    if (slot.present() && !std::isfinite(f.Number(slot))) {
      if (!columns.empty()) {
        columns += ", ";
      }
      columns += formats_[type].columns[static_cast<std::size_t>(slot.index)];
    }
  }
  RejectRecord(where, formats_[type].name + ": column(s) " + columns +
                          " not a finite number; record not used");
}

void DataflashAssembler::AddUsedRecord(std::uint8_t type, const MessageBinding& binding,
                                       const RecordFields& fields, const RecordLocation& where) {
  switch (binding.kind) {
    case MessageKind::kImu:
      AddImu(type, binding, fields, where);
      break;
    case MessageKind::kGyr:
    case MessageKind::kAcc:
      AddRaw(type, binding, fields, where);
      break;
    case MessageKind::kGps:
      AddGps(type, binding, fields, where);
      break;
    case MessageKind::kGpa:
      AddGpa(type, binding, fields, where);
      break;
    case MessageKind::kMag:
      AddMag(type, binding, fields, where);
      break;
    case MessageKind::kAtt:
      AddAtt(type, binding, fields, where);
      break;
    case MessageKind::kCam:
    case MessageKind::kTrig:
      AddCamera(type, binding, fields, where);
      break;
    case MessageKind::kParm:
      AddParm(type, binding, fields, where);
      break;
    case MessageKind::kFmtu:
      AddFmtu(binding, fields, where);
      break;
    case MessageKind::kMult:
      AddMult(binding, fields);
      break;
    case MessageKind::kUnit:
    case MessageKind::kOther:
      break;
  }
}

void DataflashAssembler::AddImu(std::uint8_t type, const MessageBinding& b, const RecordFields& f,
                                const RecordLocation& where) {
  const double t = f.Number(b.slot(Role::kTime));
  const double gx = f.Number(b.slot(Role::kX));
  const double gy = f.Number(b.slot(Role::kY));
  const double gz = f.Number(b.slot(Role::kZ));
  const double ax = f.Number(b.slot(Role::kX2));
  const double ay = f.Number(b.slot(Role::kY2));
  const double az = f.Number(b.slot(Role::kZ2));
  // The sum is finite exactly when every term is (the values are far from overflowing).
  if (!std::isfinite(t + gx + gy + gz + ax + ay + az)) {
    RejectNonFinite(type, b, f,
                    {Role::kTime, Role::kX, Role::kY, Role::kZ, Role::kX2, Role::kY2, Role::kZ2},
                    where);
    return;
  }
  ImuSample& sample = log_.imu.emplace_back();
  sample.t_log_s = t;
  sample.gyro_in_imu_rad_s = Eigen::Vector3d(gx, gy, gz);
  sample.accel_in_imu_m_s2 = Eigen::Vector3d(ax, ay, az);
  sample.instance = InstanceOf(b, f);
}

void DataflashAssembler::AddRaw(std::uint8_t type, const MessageBinding& b, const RecordFields& f,
                                const RecordLocation& where) {
  const FieldSlot& sample_slot = b.slot(Role::kSampleTime);
  const double t = f.Number(sample_slot.present() ? sample_slot : b.slot(Role::kTime));
  const double x = f.Number(b.slot(Role::kX));
  const double y = f.Number(b.slot(Role::kY));
  const double z = f.Number(b.slot(Role::kZ));
  if (!std::isfinite(t + x + y + z)) {
    RejectNonFinite(type, b, f, {Role::kTime, Role::kSampleTime, Role::kX, Role::kY, Role::kZ},
                    where);
    return;
  }
  const auto instance = static_cast<std::size_t>(InstanceOf(b, f));
  std::vector<std::vector<RawSample>>& samples = b.kind == MessageKind::kGyr ? gyr_ : acc_;
  if (samples.size() <= instance) {
    samples.resize(instance + 1);
  }
  samples[instance].push_back({t, Eigen::Vector3d(x, y, z)});
}

void DataflashAssembler::AddGps(std::uint8_t type, const MessageBinding& b, const RecordFields& f,
                                const RecordLocation& where) {
  const double t = f.Number(b.slot(Role::kTime));
  const double lat = f.Number(b.slot(Role::kLat));
  const double lon = f.Number(b.slot(Role::kLon));
  const double alt = f.Number(b.slot(Role::kAlt));
  if (!std::isfinite(t + lat + lon + alt)) {
    RejectNonFinite(type, b, f, {Role::kTime, Role::kLat, Role::kLon, Role::kAlt}, where);
    return;
  }
  if (std::abs(lat) > 90.0 || std::abs(lon) > 180.0) {
    RejectRecord(where, formats_[type].name + ": latitude " + FormatDouble(lat) +
                            " deg or longitude " + FormatDouble(lon) +
                            " deg out of range; record not used");
    return;
  }
  GnssSample g;
  g.t_log_s = t;
  const double week = f.Number(b.slot(Role::kGpsWeek));
  const double tow = f.Number(b.slot(Role::kGpsTow));
  if (std::isfinite(week) && week > 0.0 && std::isfinite(tow)) {
    g.gps_week = static_cast<int>(week);
    g.gps_tow_s = tow;
  }
  const double status = f.Number(b.slot(Role::kStatus));
  g.fix_type = std::isfinite(status) ? static_cast<int>(status) : 0;
  const double sats = f.Number(b.slot(Role::kNumSats));
  g.num_satellites = std::isfinite(sats) ? static_cast<int>(sats) : 0;
  g.hdop = f.Number(b.slot(Role::kHdop));
  g.lat_deg = lat;
  g.lon_deg = lon;
  g.h_msl_m = alt;
  g.h_ellipsoid_m = kNaN;
  g.h_sigma_m = kNaN;
  g.v_sigma_m = kNaN;
  g.ground_speed_m_s = f.Number(b.slot(Role::kSpeed));
  g.course_over_ground_rad = f.Number(b.slot(Role::kCourse)) * kRadPerDeg;
  g.velocity_in_ned_m_s = Eigen::Vector3d(g.ground_speed_m_s * std::cos(g.course_over_ground_rad),
                                          g.ground_speed_m_s * std::sin(g.course_over_ground_rad),
                                          f.Number(b.slot(Role::kVelocityDown)));
  g.instance = InstanceOf(b, f);
  const auto instance = static_cast<std::size_t>(g.instance);
  if (last_gps_.size() <= instance) {
    last_gps_.resize(instance + 1);
  }
  last_gps_[instance] = {static_cast<std::int64_t>(log_.gnss.size()), t};
  log_.gnss.push_back(g);
}

void DataflashAssembler::AddGpa(std::uint8_t type, const MessageBinding& b, const RecordFields& f,
                                const RecordLocation& where) {
  const double t = f.Number(b.slot(Role::kTime));
  const int instance = InstanceOf(b, f);
  const auto index = static_cast<std::size_t>(instance);
  if (index >= last_gps_.size() || last_gps_[index].index < 0 || last_gps_[index].time_s != t) {
    RejectRecord(where, formats_[type].name + " of instance " + std::to_string(instance) +
                            " follows no GPS record with the same time; not used");
    return;
  }
  GnssSample& g = log_.gnss[static_cast<std::size_t>(last_gps_[index].index)];
  last_gps_[index].index = -1;  // one GPA per GPS record
  const double h_accuracy = f.Number(b.slot(Role::kHAccuracy));
  const double v_accuracy = f.Number(b.slot(Role::kVAccuracy));
  // ArduPilot writes 0 when the receiver reports no accuracy.
  g.h_sigma_m = std::isfinite(h_accuracy) && h_accuracy > 0.0 ? h_accuracy : kNaN;
  g.v_sigma_m = std::isfinite(v_accuracy) && v_accuracy > 0.0 ? v_accuracy : kNaN;
  const double sample_time = f.Number(b.slot(Role::kSampleTime));
  if (std::isfinite(sample_time) && sample_time > 0.0) {
    g.t_log_s = sample_time;
  }
  const double h_ellipsoid = f.Number(b.slot(Role::kAltEllipsoid));
  if (std::isfinite(h_ellipsoid) && h_ellipsoid > kUnknownEllipsoidHeightM) {
    g.h_ellipsoid_m = h_ellipsoid;
  }
}

void DataflashAssembler::AddMag(std::uint8_t type, const MessageBinding& b, const RecordFields& f,
                                const RecordLocation& where) {
  const double t = f.Number(b.slot(Role::kTime));
  const double x = f.Number(b.slot(Role::kX));
  const double y = f.Number(b.slot(Role::kY));
  const double z = f.Number(b.slot(Role::kZ));
  if (!std::isfinite(t + x + y + z)) {
    RejectNonFinite(type, b, f, {Role::kTime, Role::kX, Role::kY, Role::kZ}, where);
    return;
  }
  MagSample& sample = log_.mag.emplace_back();
  sample.t_log_s = t;
  sample.mag_in_imu_gauss = Eigen::Vector3d(x, y, z);
  sample.instance = InstanceOf(b, f);
}

void DataflashAssembler::AddAtt(std::uint8_t type, const MessageBinding& b, const RecordFields& f,
                                const RecordLocation& where) {
  const double t = f.Number(b.slot(Role::kTime));
  const double roll = f.Number(b.slot(Role::kRoll));
  const double pitch = f.Number(b.slot(Role::kPitch));
  const double yaw = f.Number(b.slot(Role::kYaw));
  if (!std::isfinite(t + roll + pitch + yaw)) {
    RejectNonFinite(type, b, f, {Role::kTime, Role::kRoll, Role::kPitch, Role::kYaw}, where);
    return;
  }
  OnboardAttitudeSample& sample = log_.onboard_attitude.emplace_back();
  sample.t_log_s = t;
  sample.ned_from_imu.roll_rad = roll * kRadPerDeg;
  sample.ned_from_imu.pitch_rad = pitch * kRadPerDeg;
  sample.ned_from_imu.yaw_rad = yaw * kRadPerDeg;
}

void DataflashAssembler::AddCamera(std::uint8_t type, const MessageBinding& b,
                                   const RecordFields& f, const RecordLocation& where) {
  const double image = f.Number(b.slot(Role::kImageNumber));
  const int sequence = std::isfinite(image) ? static_cast<int>(image) : -1;
  if (b.slot(Role::kTime).present()) {
    const double t = f.Number(b.slot(Role::kTime));
    if (!std::isfinite(t)) {
      RejectNonFinite(type, b, f, {Role::kTime}, where);
      return;
    }
    log_.triggers.push_back({t, KindSource(b.kind), sequence, "", InstanceOf(b, f)});
    return;
  }
  const double tow = f.Number(b.slot(Role::kGpsTow));
  const double week = f.Number(b.slot(Role::kGpsWeek));
  if (!std::isfinite(tow + week) || week <= 0.0) {
    RejectRecord(where, formats_[type].name +
                            " carries no logger time and no valid GPS time; record not used");
    return;
  }
  pending_cameras_.push_back({static_cast<int>(week), tow, sequence, KindSource(b.kind), where});
}

void DataflashAssembler::AddParm(std::uint8_t type, const MessageBinding& b, const RecordFields& f,
                                 const RecordLocation& where) {
  const std::string_view name = f.Text(b.slot(Role::kName));
  const double value = f.Number(b.slot(Role::kValue));
  if (name.empty() || !std::isfinite(value)) {
    RejectRecord(where, formats_[type].name + ": empty name or non-finite value; not used");
    return;
  }
  const auto [it, inserted] = log_.parameters.try_emplace(std::string(name), value);
  if (!inserted && it->second != value) {
    Warn(where, "parameter " + it->first + " changes from " + FormatDouble(it->second) + " to " +
                    FormatDouble(value) + "; the last value is kept");
    it->second = value;
  }
}

void DataflashAssembler::AddFmtu(const MessageBinding& b, const RecordFields& f,
                                 const RecordLocation& where) {
  const double target = f.Number(b.slot(Role::kValue));
  if (!std::isfinite(target) || target < 0.0 || target > 255.0 ||
      !defined_[static_cast<std::size_t>(target)]) {
    Warn(where, "FMTU for type " + FormatDouble(target) + ", which has no FMT; ignored");
    return;
  }
  const auto type = static_cast<std::uint8_t>(target);
  formats_[type].unit_ids = std::string(f.Text(b.slot(Role::kUnitIds)));
  formats_[type].multiplier_ids = std::string(f.Text(b.slot(Role::kMultIds)));
  CheckMultipliers(type, where);
}

void DataflashAssembler::AddMult(const MessageBinding& b, const RecordFields& f) {
  const char id = IdCharacter(f, b.slot(Role::kName));
  const double value = f.Number(b.slot(Role::kValue));
  if (id != '\0' && std::isfinite(value)) {
    multipliers_[id] = value;
  }
}

void DataflashAssembler::CheckMultipliers(std::uint8_t type, const RecordLocation& where) {
  const MessageFormat& format = formats_[type];
  const MessageBinding& binding = bindings_[type];
  for (int r = 0; r < kRoleCount; ++r) {
    const auto role = static_cast<Role>(r);
    const FieldSlot& slot = binding.slot(role);
    if (!slot.present() || role == Role::kInstance || role == Role::kName ||
        role == Role::kUnitIds || role == Role::kMultIds ||
        static_cast<std::size_t>(slot.index) >= format.multiplier_ids.size()) {
      continue;
    }
    const char id = format.multiplier_ids[static_cast<std::size_t>(slot.index)];
    std::optional<double> multiplier = StandardMultiplier(id);
    if (const auto it = multipliers_.find(id); it != multipliers_.end() && it->second != 0.0) {
      multiplier = it->second;
    }
    if (!multiplier) {
      continue;  // '-' (none) or '?' (unknown): nothing to compare
    }
    if (std::abs(*multiplier - slot.binary_scale) > 1e-9 * std::abs(slot.binary_scale)) {
      Warn(where, "FMTU of " + format.name + ": column " +
                      format.columns[static_cast<std::size_t>(slot.index)] + " has multiplier '" +
                      std::string(1, id) + "' (" + FormatDouble(*multiplier) +
                      ") but its format character '" + std::string(1, slot.type) +
                      "' and unit give " + FormatDouble(slot.binary_scale) +
                      "; the format-character scaling is used");
    }
  }
}

void DataflashAssembler::MergeRawImu() {
  const std::size_t instances = std::max(gyr_.size(), acc_.size());
  bool merged_any = false;
  for (std::size_t i = 0; i < instances; ++i) {
    std::vector<RawSample> no_samples;
    std::vector<RawSample>& gyr = i < gyr_.size() ? gyr_[i] : no_samples;
    std::vector<RawSample>& acc = i < acc_.size() ? acc_[i] : no_samples;
    if (gyr.empty() && acc.empty()) {
      continue;
    }
    const std::string which = "instance " + std::to_string(i);
    if (!options_.prefer_raw_imu || gyr.empty() || acc.empty()) {
      Warn({}, which + ": " + std::to_string(gyr.size()) + " GYR and " +
                   std::to_string(acc.size()) + " ACC samples not used (" +
                   (options_.prefer_raw_imu ? "both are needed" : "prefer_raw_imu is off") + ")");
      continue;
    }
    const auto by_time = [](const RawSample& a, const RawSample& b) {
      return a.t_log_s < b.t_log_s;
    };
    std::stable_sort(gyr.begin(), gyr.end(), by_time);
    std::stable_sort(acc.begin(), acc.end(), by_time);
    const auto replaced = std::erase_if(
        log_.imu, [&](const ImuSample& s) { return s.instance == static_cast<int>(i); });
    std::int64_t unpaired = 0;
    std::size_t j = 0;
    std::size_t added = 0;
    for (const RawSample& g : gyr) {
      while (j + 1 < acc.size() && acc[j + 1].t_log_s <= g.t_log_s) {
        ++j;
      }
      Eigen::Vector3d accel;
      if (acc[j].t_log_s == g.t_log_s) {
        accel = acc[j].value;
      } else if (j + 1 < acc.size() && acc[j].t_log_s < g.t_log_s &&
                 acc[j + 1].t_log_s - acc[j].t_log_s <= options_.max_raw_imu_gap_s) {
        const double w = (g.t_log_s - acc[j].t_log_s) / (acc[j + 1].t_log_s - acc[j].t_log_s);
        accel = (1.0 - w) * acc[j].value + w * acc[j + 1].value;
      } else {
        ++unpaired;
        continue;
      }
      ImuSample& sample = log_.imu.emplace_back();
      sample.t_log_s = g.t_log_s;
      sample.gyro_in_imu_rad_s = g.value;
      sample.accel_in_imu_m_s2 = accel;
      sample.instance = static_cast<int>(i);
      ++added;
    }
    merged_any = true;
    Warn({}, which + ": " + std::to_string(added) +
                 " IMU samples built from GYR/ACC (timed by SampleUS) replace " +
                 std::to_string(replaced) + " IMU records");
    if (unpaired > 0) {
      Warn({}, which + ": " + std::to_string(unpaired) + " GYR samples have no ACC sample within " +
                   FormatDouble(options_.max_raw_imu_gap_s) + " s; not used");
      log_.report.bad_records += unpaired;
    }
  }
  if (merged_any) {
    std::stable_sort(log_.imu.begin(), log_.imu.end(),
                     [](const ImuSample& a, const ImuSample& b) { return a.t_log_s < b.t_log_s; });
  }
}

void DataflashAssembler::TimeCameraEvents() {
  if (pending_cameras_.empty()) {
    return;
  }
  // (GPS seconds since the GPS epoch, logger time) of every fix with GPS time.
  std::vector<std::pair<double, double>> fixes;
  for (const GnssSample& g : log_.gnss) {
    if (g.gps_week >= 0) {
      fixes.emplace_back(g.gps_week * kSecondsPerWeek + g.gps_tow_s, g.t_log_s);
    }
  }
  std::sort(fixes.begin(), fixes.end());
  std::int64_t timed = 0;
  for (const PendingCamera& camera : pending_cameras_) {
    if (fixes.empty()) {
      RejectRecord(camera.where, camera.source +
                                     " carries only GPS time and the log has no GPS fix with GPS "
                                     "time to map it to the logger clock; not used");
      continue;
    }
    const double gps_s = camera.gps_week * kSecondsPerWeek + camera.gps_tow_s;
    auto it = std::lower_bound(fixes.begin(), fixes.end(), std::make_pair(gps_s, -1e300));
    if (it == fixes.end() ||
        (it != fixes.begin() && gps_s - std::prev(it)->first < it->first - gps_s)) {
      it = it == fixes.begin() ? it : std::prev(it);
    }
    log_.triggers.push_back({it->second + (gps_s - it->first), camera.source, camera.sequence, ""});
    ++timed;
  }
  if (timed > 0) {
    Warn({}, std::to_string(timed) +
                 " CAM/TRIG records carry no logger time: their t_log_s is their GPS time mapped "
                 "through the GPS fix nearest in GPS time");
  }
  std::stable_sort(
      log_.triggers.begin(), log_.triggers.end(),
      [](const TriggerEvent& a, const TriggerEvent& b) { return a.t_log_s < b.t_log_s; });
}

SensorLog DataflashAssembler::Finish() {
  MergeRawImu();
  TimeCameraEvents();
  for (int type = 0; type < 256; ++type) {
    FlushCounts(static_cast<std::uint8_t>(type));
  }
  if (warning_count_ > static_cast<std::int64_t>(log_.report.warnings.size())) {
    log_.report.warnings.push_back(
        source_ + ": " +
        std::to_string(warning_count_ - static_cast<std::int64_t>(log_.report.warnings.size())) +
        " more warnings not listed (max_listed_warnings = " +
        std::to_string(options_.max_listed_warnings) + ")");
  }
  return std::move(log_);
}

}  // namespace dataflash
}  // namespace boresight
