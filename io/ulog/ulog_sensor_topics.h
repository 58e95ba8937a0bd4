// Turns the DATA records of the PX4 topics a GNSS/IMU calibration needs into SensorLog samples.
//
// Topics and fields (found by name in the log's own FORMAT records, whatever their order):
// - sensor_combined -> ImuSample at `timestamp` (the gyro time): gyro_rad[3] (rad/s) and
//   accelerometer_m_s2[3] (specific force, m/s^2), both in PX4's body frame FRD, which is the
//   `imu` frame (x forward, y right, z down; the board rotation SENS_BOARD_ROT is already
//   applied by PX4). The accelerometer time is timestamp + accelerometer_timestamp_relative
//   (microseconds); the difference is kept per sample. A record whose relative time is the
//   invalid marker 0x7fffffff has no accelerometer value and is rejected.
//   Old logs (2016-2017) also carry magnetometer_ga[3] with magnetometer_timestamp_relative:
//   each new magnetometer time becomes a MagSample when the log has no vehicle_magnetometer.
// - vehicle_magnetometer -> MagSample (magnetometer_ga[3], gauss, body FRD) at timestamp_sample
//   (else timestamp); instance = multi_id.
// - sensor_gps or vehicle_gps_position -> GnssSample (instance = multi_id) at timestamp_sample
//   (else timestamp). Latitude/longitude: `latitude_deg`/`longitude_deg` (degrees) when present,
//   else `lat`/`lon`: integer types are 1e-7 degrees, floating types degrees. Heights:
//   `altitude_msl_m`/`altitude_ellipsoid_m` (m), else `alt`/`alt_ellipsoid`: integers in mm,
//   floating in m; a missing ellipsoid height is NaN. eph/epv (m) are the horizontal and
//   vertical sigmas (NaN when missing), vel_n_m_s, vel_e_m_s, vel_d_m_s the NED velocity, vel_m_s
//   the ground speed, cog_rad the course over ground, satellites_used, fix_type, hdop.
//   time_utc_usec (UTC microseconds, 0 = none) valid at timestamp + timestamp_time_relative is
//   moved to the sample's time and converted to GPS week and seconds of week.
// - vehicle_attitude -> OnboardAttitudeSample at timestamp_sample (else timestamp): q[4] is a
//   Hamilton quaternion stored w, x, y, z (this is the only place where that order appears),
//   rotating body FRD into NED, i.e. ned_from_imu; it is normalised and given as yaw/pitch/roll.
//   A quaternion whose norm is off 1 by more than 1 % or not finite is rejected.
// - camera_trigger, camera_capture -> TriggerEvent at timestamp with sequence = seq and
//   instance = multi_id; a camera_capture whose `result` is not 1 (capture failed or
//   unconfirmed) is not an event and is counted and reported.
// Records with non-finite or out-of-range values are rejected (bad_records, a warning). A topic
// lacking a field it needs is reported once and its records are not used.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "calib/imu/sensor_log.h"
#include "io/ulog/ulog_contents.h"
#include "io/ulog/ulog_warnings.h"

namespace boresight::ulog {

class SensorTopicMapper {
 public:
  // `formats` must outlive the mapper and hold the format of every subscription passed in.
  SensorTopicMapper(const FormatSet* formats, const std::string& source, ReadReport* report,
                    WarningSink* warnings);
  ~SensorTopicMapper();
  SensorTopicMapper(const SensorTopicMapper&) = delete;
  SensorTopicMapper& operator=(const SensorTopicMapper&) = delete;

  // Maps one DATA record (see ParseUlog's DataHandler).
  void OnData(const Subscription& subscription, std::span<const std::uint8_t> record,
              std::int64_t offset);

  // Moves the samples into *log (imu, mag, gnss, onboard_attitude, triggers). GNSS comes from the
  // first topic of `gnss_topics` the log has records of, the magnetometer from
  // vehicle_magnetometer, else from sensor_combined; topics not used are reported. Samples are
  // in time order. accel_time_offset_s[i] = accelerometer time - log->imu[i].t_log_s.
  void Finish(const std::vector<std::string>& gnss_topics, SensorLog* log,
              std::vector<double>* accel_time_offset_s, std::string* gnss_topic,
              std::string* mag_topic);

 private:
  struct Decoder;
  Decoder* DecoderFor(const Subscription& subscription);

  const FormatSet* formats_;
  std::string source_;
  ReadReport* report_;
  WarningSink* warnings_;
  std::map<int, std::unique_ptr<Decoder>> decoders_;  // by msg_id

  std::vector<ImuSample> imu_;
  std::vector<double> accel_time_offset_s_;
  std::map<std::string, std::vector<MagSample>> mag_by_topic_;
  std::map<std::string, std::vector<GnssSample>> gnss_by_topic_;
  std::vector<OnboardAttitudeSample> attitude_;
  std::vector<TriggerEvent> triggers_;
};

}  // namespace boresight::ulog
