#include "io/ulog/ulog_sensor_topics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include <Eigen/Geometry>

#include "calib/geometry/rotation.h"
#include "io/ulog/ulog_gps_time.h"

namespace boresight::ulog {
namespace {

constexpr std::int32_t kInvalidRelativeTimestamp = 0x7fffffff;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMaxQuaternionNormError = 0.01;

enum class Kind { kNone, kImu, kMag, kGnss, kAttitude, kTrigger };

Kind KindOfTopic(const std::string& topic) {
  if (topic == "sensor_combined") return Kind::kImu;
  if (topic == "vehicle_magnetometer") return Kind::kMag;
  if (topic == "sensor_gps" || topic == "vehicle_gps_position") return Kind::kGnss;
  if (topic == "vehicle_attitude") return Kind::kAttitude;
  if (topic == "camera_trigger" || topic == "camera_capture") return Kind::kTrigger;
  return Kind::kNone;
}

using Record = std::span<const std::uint8_t>;

double Number(Record record, const std::optional<FieldLocation>& field, int index = 0,
              double missing = kNaN) {
  if (!field) return missing;
  return ReadNumber(record, *field, index).value_or(missing);
}

bool ReadVector3(Record record, const std::optional<FieldLocation>& field, Eigen::Vector3d* out) {
  for (int i = 0; i < 3; ++i) (*out)[i] = Number(record, field, i);
  return out->allFinite();
}

}  // namespace

struct SensorTopicMapper::Decoder {
  Kind kind = Kind::kNone;
  std::int64_t subscription_offset = -1;  // of the 'A' message it was built for
  bool usable = false;
  std::string label;  // "sensor_gps[1] (msg_id 7)"
  std::optional<FieldLocation> timestamp, timestamp_sample;
  // sensor_combined
  std::optional<FieldLocation> gyro, accel, accel_relative, mag, mag_relative;
  std::int64_t last_mag_time_us = std::numeric_limits<std::int64_t>::min();
  // vehicle_magnetometer uses `mag`; GNSS:
  std::optional<FieldLocation> lat, lon, alt_msl, alt_ellipsoid, eph, epv, hdop, vel_n, vel_e,
      vel_d, vel, cog, satellites, fix_type, time_utc, time_relative;
  double lat_lon_scale = 1.0;  // to degrees
  double alt_scale = 1.0;      // to metres
  double alt_ellipsoid_scale = 1.0;
  // vehicle_attitude
  std::optional<FieldLocation> q;
  // camera topics
  std::optional<FieldLocation> seq, result;
  std::uint64_t last_timestamp_us = 0;
};

SensorTopicMapper::SensorTopicMapper(const FormatSet* formats, const std::string& source,
                                     ReadReport* report, WarningSink* warnings)
    : formats_(formats), source_(source), report_(report), warnings_(warnings) {}

SensorTopicMapper::~SensorTopicMapper() = default;

SensorTopicMapper::Decoder* SensorTopicMapper::DecoderFor(const Subscription& sub) {
  auto& slot = decoders_[sub.msg_id];
  if (slot && slot->subscription_offset == sub.offset) return slot.get();
  slot = std::make_unique<Decoder>();
  Decoder& d = *slot;
  d.subscription_offset = sub.offset;
  d.kind = KindOfTopic(sub.topic);
  d.label = (sub.multi_id == 0 ? sub.topic : sub.topic + "[" + std::to_string(sub.multi_id) + "]") +
            " (msg_id " + std::to_string(sub.msg_id) + ")";
  if (d.kind == Kind::kNone) return slot.get();
  const auto field = [&](const char* name) { return formats_->Locate(sub.topic, name); };
  std::string missing;
  const auto require = [&](const std::optional<FieldLocation>& location, const char* name,
                           int length) {
    if (!location || location->array_length < length) {
      missing += missing.empty() ? "" : ", ";
      missing += std::string(name) + (length > 1 ? "[" + std::to_string(length) + "]" : "");
    }
  };
  d.timestamp = field("timestamp");
  if (!d.timestamp || (d.timestamp->type != BasicType::kUint64)) {
    missing = "timestamp (uint64_t)";
    d.timestamp.reset();
  }
  d.timestamp_sample = field("timestamp_sample");
  switch (d.kind) {
    case Kind::kImu:
      d.gyro = field("gyro_rad");
      d.accel = field("accelerometer_m_s2");
      d.accel_relative = field("accelerometer_timestamp_relative");
      d.mag = field("magnetometer_ga");
      d.mag_relative = field("magnetometer_timestamp_relative");
      require(d.gyro, "gyro_rad", 3);
      require(d.accel, "accelerometer_m_s2", 3);
      require(d.accel_relative, "accelerometer_timestamp_relative", 1);
      break;
    case Kind::kMag:
      d.mag = field("magnetometer_ga");
      require(d.mag, "magnetometer_ga", 3);
      break;
    case Kind::kGnss: {
      d.lat = field("latitude_deg");
      d.lon = field("longitude_deg");
      if (!d.lat || !d.lon) {
        d.lat = field("lat");
        d.lon = field("lon");
        if (d.lat && IsIntegerType(d.lat->type)) d.lat_lon_scale = 1e-7;
      }
      d.alt_msl = field("altitude_msl_m");
      if (!d.alt_msl) {
        d.alt_msl = field("alt");
        if (d.alt_msl && IsIntegerType(d.alt_msl->type)) d.alt_scale = 1e-3;
      }
      d.alt_ellipsoid = field("altitude_ellipsoid_m");
      if (!d.alt_ellipsoid) {
        d.alt_ellipsoid = field("alt_ellipsoid");
        if (d.alt_ellipsoid && IsIntegerType(d.alt_ellipsoid->type)) d.alt_ellipsoid_scale = 1e-3;
      }
      require(d.lat, "latitude_deg or lat", 1);
      require(d.lon, "longitude_deg or lon", 1);
      require(d.alt_msl, "altitude_msl_m or alt", 1);
      d.eph = field("eph");
      d.epv = field("epv");
      d.hdop = field("hdop");
      d.vel_n = field("vel_n_m_s");
      d.vel_e = field("vel_e_m_s");
      d.vel_d = field("vel_d_m_s");
      d.vel = field("vel_m_s");
      d.cog = field("cog_rad");
      d.satellites = field("satellites_used");
      d.fix_type = field("fix_type");
      d.time_utc = field("time_utc_usec");
      d.time_relative = field("timestamp_time_relative");
      break;
    }
    case Kind::kAttitude:
      d.q = field("q");
      require(d.q, "q", 4);
      break;
    case Kind::kTrigger:
      d.seq = field("seq");
      d.result = field("result");
      break;
    case Kind::kNone:
      break;
  }
  d.usable = missing.empty();
  if (!d.usable) {
    warnings_->Add("topic", source_ + ": offset " + std::to_string(sub.offset) + ": " + d.label +
                                " lacks " + missing + ": its records are not used");
  }
  return slot.get();
}

void SensorTopicMapper::OnData(const Subscription& sub, Record record, std::int64_t offset) {
  Decoder* decoder = DecoderFor(sub);
  if (decoder->kind == Kind::kNone || !decoder->usable) return;
  Decoder& d = *decoder;
  const auto bad = [&](const std::string& reason) {
    ++report_->bad_records;
    warnings_->Add("value", source_ + ": offset " + std::to_string(offset) + ": " + d.label + ": " +
                                reason + ": record rejected");
  };
  const std::uint64_t timestamp_us = ReadUint64(record, *d.timestamp).value_or(0);
  if (timestamp_us < d.last_timestamp_us) {
    warnings_->Add("time", source_ + ": offset " + std::to_string(offset) + ": " + d.label +
                               ": timestamp " + std::to_string(timestamp_us) +
                               " us goes back from " + std::to_string(d.last_timestamp_us) +
                               " us: record kept");
  }
  d.last_timestamp_us = timestamp_us;
  std::uint64_t sample_us = timestamp_us;
  if (d.timestamp_sample && IsIntegerType(d.timestamp_sample->type)) {
    const double value = Number(record, d.timestamp_sample, 0, 0.0);
    if (value > 0.0) sample_us = static_cast<std::uint64_t>(value);
  }
  const double t_sample_s = static_cast<double>(sample_us) * 1e-6;

  switch (d.kind) {
    case Kind::kImu: {
      ImuSample sample;
      sample.t_log_s = static_cast<double>(timestamp_us) * 1e-6;
      sample.instance = sub.multi_id;
      const double relative = Number(record, d.accel_relative);
      if (relative == kInvalidRelativeTimestamp) {
        return bad("accelerometer_timestamp_relative is the invalid marker, no accelerometer");
      }
      if (!ReadVector3(record, d.gyro, &sample.gyro_in_imu_rad_s) ||
          !ReadVector3(record, d.accel, &sample.accel_in_imu_m_s2)) {
        return bad("gyro_rad or accelerometer_m_s2 is not finite");
      }
      imu_.push_back(sample);
      accel_time_offset_s_.push_back(relative * 1e-6);
      if (d.mag && d.mag_relative && d.mag->array_length >= 3) {
        const double mag_relative = Number(record, d.mag_relative);
        if (!std::isfinite(mag_relative) || mag_relative == kInvalidRelativeTimestamp) return;
        const std::int64_t mag_time_us =
            static_cast<std::int64_t>(timestamp_us) + static_cast<std::int64_t>(mag_relative);
        if (mag_time_us == d.last_mag_time_us) return;
        d.last_mag_time_us = mag_time_us;
        MagSample mag;
        mag.t_log_s = static_cast<double>(mag_time_us) * 1e-6;
        mag.instance = sub.multi_id;
        if (!ReadVector3(record, d.mag, &mag.mag_in_imu_gauss)) {
          return bad("magnetometer_ga is not finite");
        }
        mag_by_topic_[sub.topic].push_back(mag);
      }
      return;
    }
    case Kind::kMag: {
      MagSample mag;
      mag.t_log_s = t_sample_s;
      mag.instance = sub.multi_id;
      if (!ReadVector3(record, d.mag, &mag.mag_in_imu_gauss)) {
        return bad("magnetometer_ga is not finite");
      }
      mag_by_topic_[sub.topic].push_back(mag);
      return;
    }
    case Kind::kGnss: {
      GnssSample fix;
      fix.t_log_s = t_sample_s;
      fix.instance = sub.multi_id;
      fix.lat_deg = Number(record, d.lat) * d.lat_lon_scale;
      fix.lon_deg = Number(record, d.lon) * d.lat_lon_scale;
      fix.h_msl_m = Number(record, d.alt_msl) * d.alt_scale;
      fix.h_ellipsoid_m = Number(record, d.alt_ellipsoid) * d.alt_ellipsoid_scale;
      if (!std::isfinite(fix.lat_deg) || !std::isfinite(fix.lon_deg) ||
          std::abs(fix.lat_deg) > 90.0 || std::abs(fix.lon_deg) > 180.0 ||
          !std::isfinite(fix.h_msl_m)) {
        return bad("latitude, longitude or height is not finite or out of range");
      }
      fix.h_sigma_m = Number(record, d.eph);
      fix.v_sigma_m = Number(record, d.epv);
      fix.hdop = Number(record, d.hdop, 0, 0.0);
      fix.velocity_in_ned_m_s = {Number(record, d.vel_n), Number(record, d.vel_e),
                                 Number(record, d.vel_d)};
      fix.ground_speed_m_s =
          d.vel ? Number(record, d.vel)
                : std::hypot(fix.velocity_in_ned_m_s.x(), fix.velocity_in_ned_m_s.y());
      fix.course_over_ground_rad = Number(record, d.cog);
      fix.num_satellites = static_cast<int>(Number(record, d.satellites, 0, 0.0));
      fix.fix_type = static_cast<int>(Number(record, d.fix_type, 0, 0.0));
      const std::uint64_t utc_us = d.time_utc ? ReadUint64(record, *d.time_utc).value_or(0) : 0;
      if (utc_us > 0) {
        // time_utc_usec holds at timestamp + timestamp_time_relative: move it to the sample time.
        const double relative_us = Number(record, d.time_relative, 0, 0.0);
        const std::int64_t utc_at_sample_us =
            static_cast<std::int64_t>(utc_us) + static_cast<std::int64_t>(sample_us) -
            static_cast<std::int64_t>(timestamp_us) - static_cast<std::int64_t>(relative_us);
        GpsTimeFromUnixUtcUs(utc_at_sample_us, &fix.gps_week, &fix.gps_tow_s);
      }
      gnss_by_topic_[sub.topic].push_back(fix);
      return;
    }
    case Kind::kAttitude: {
      // PX4 stores q as w, x, y, z; Eigen's constructor takes the same order.
      const Eigen::Quaterniond ned_from_imu(Number(record, d.q, 0), Number(record, d.q, 1),
                                            Number(record, d.q, 2), Number(record, d.q, 3));
      const double norm = ned_from_imu.norm();
      if (!std::isfinite(norm) || std::abs(norm - 1.0) > kMaxQuaternionNormError) {
        return bad("q is not a unit quaternion (norm " + std::to_string(norm) + ")");
      }
      OnboardAttitudeSample attitude;
      attitude.t_log_s = t_sample_s;
      attitude.ned_from_imu =
          YawPitchRollFromNedFromBody(ned_from_imu.normalized().toRotationMatrix());
      attitude_.push_back(attitude);
      return;
    }
    case Kind::kTrigger: {
      if (d.result) {
        const double result = Number(record, d.result);
        if (result != 1.0) {
          warnings_->Add("capture", source_ + ": offset " + std::to_string(offset) + ": " +
                                        d.label + ": result " +
                                        std::to_string(static_cast<int>(result)) +
                                        " (capture failed or unconfirmed): not used as an event");
          return;
        }
      }
      TriggerEvent event;
      event.t_log_s = static_cast<double>(timestamp_us) * 1e-6;
      event.source = sub.topic;
      event.instance = sub.multi_id;
      event.sequence = d.seq ? static_cast<int>(Number(record, d.seq, 0, -1.0)) : -1;
      triggers_.push_back(event);
      return;
    }
    case Kind::kNone:
      return;
  }
}

void SensorTopicMapper::Finish(const std::vector<std::string>& gnss_topics, SensorLog* log,
                               std::vector<double>* accel_time_offset_s, std::string* gnss_topic,
                               std::string* mag_topic) {
  const auto by_time = [](const auto& a, const auto& b) { return a.t_log_s < b.t_log_s; };
  log->imu = std::move(imu_);
  *accel_time_offset_s = std::move(accel_time_offset_s_);

  gnss_topic->clear();
  for (const std::string& topic : gnss_topics) {
    const auto it = gnss_by_topic_.find(topic);
    if (it != gnss_by_topic_.end() && !it->second.empty()) {
      *gnss_topic = topic;
      break;
    }
  }
  for (auto& [topic, fixes] : gnss_by_topic_) {
    if (topic == *gnss_topic) {
      log->gnss = std::move(fixes);
    } else {
      warnings_->Add("topic", source_ + ": " + std::to_string(fixes.size()) + " GNSS records of " +
                                  topic + " not used" +
                                  (gnss_topic->empty() ? " (not among the GNSS topics to read)"
                                                       : ": " + *gnss_topic + " is preferred"));
    }
  }
  std::stable_sort(log->gnss.begin(), log->gnss.end(), by_time);

  *mag_topic = mag_by_topic_.count("vehicle_magnetometer") != 0 ? "vehicle_magnetometer"
               : mag_by_topic_.count("sensor_combined") != 0    ? "sensor_combined"
                                                                : "";
  for (auto& [topic, samples] : mag_by_topic_) {
    if (topic == *mag_topic) {
      log->mag = std::move(samples);
    } else {
      warnings_->Add("topic", source_ + ": " + std::to_string(samples.size()) +
                                  " magnetometer samples of " + topic + " not used: " + *mag_topic +
                                  " is preferred");
    }
  }
  std::stable_sort(log->mag.begin(), log->mag.end(), by_time);

  log->onboard_attitude = std::move(attitude_);
  std::stable_sort(log->onboard_attitude.begin(), log->onboard_attitude.end(), by_time);
  log->triggers = std::move(triggers_);
  std::stable_sort(log->triggers.begin(), log->triggers.end(), by_time);
}

}  // namespace boresight::ulog
