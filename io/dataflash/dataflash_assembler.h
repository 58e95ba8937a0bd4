// DataflashAssembler: turns decoded DataFlash records (binary or text) into a SensorLog and its
// ReadReport. The binary and text readers frame the records; this class keeps the message
// definitions (FMT, FMTU, MULT) and converts the messages listed in dataflash_binding.h.
//
// Output units and frames: t_log_s in seconds of the logger clock (TimeUS / 1e6; old TimeMS / 1e3);
// gyro rad/s and specific force m/s^2 in the imu frame (x forward, y right, z down); magnetic
// field in gauss (MAG stores milligauss); latitude/longitude in degrees, heights in metres (GPS.Alt
// above mean sea level, GPA.AEl above the WGS84 ellipsoid); attitude angles in radians (ATT stores
// degrees).
//
// Scaling: only the format characters scale values (c C e E x0.01, L x1e-7), followed by the
// fixed unit conversions of dataflash_binding.h. FMTU multipliers are never applied; when a log
// has them, each used column's multiplier is checked against that scaling and every disagreement
// is reported as a warning.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "calib/imu/sensor_log.h"
#include "io/dataflash/dataflash_binding.h"
#include "io/dataflash/dataflash_format.h"
#include "io/dataflash/dataflash_read_options.h"
#include "io/dataflash/dataflash_record.h"

namespace boresight::dataflash {

// Where a record came from: a byte offset (binary logs) or a 1-based line (text logs).
struct RecordLocation {
  std::int64_t offset_bytes = -1;  // -1 when not a binary record
  int line = 0;                    // 0 when not a text record
};

class DataflashAssembler {
 public:
  // `source` names the input in every warning. Throws std::invalid_argument on bad options.
  DataflashAssembler(std::string source, const DataflashReadOptions& options);

  // Length in bytes (header included) of every type; 0 for types without a definition. FMT
  // (type 128) is defined from the start.
  [[nodiscard]] const std::array<int, 256>& lengths() const { return lengths_; }
  // The definition of `type`, nullptr when there is none.
  [[nodiscard]] const MessageFormat* format(std::uint8_t type) const;
  // The type currently defined with this name, -1 when there is none.
  [[nodiscard]] int TypeOfName(std::string_view name) const;

  // An FMT record. An invalid definition is rejected (counted as a bad record, with a warning)
  // and an earlier definition of the type stays. A definition that differs from an earlier one
  // of the same type replaces it, with a warning.
  void DefineFormat(std::uint8_t type, int length_bytes, std::string_view name,
                    std::string_view format, std::string_view columns, const RecordLocation& where);

  // A record of a defined type (not FMT).
  void AddRecord(std::uint8_t type, const RecordFields& fields, const RecordLocation& where) {
    ++counts_[type];
    const MessageBinding& binding = bindings_[type];
    if (binding.kind == MessageKind::kOther) {
      return;
    }
    AddUsedRecord(type, binding, fields, where);
  }

  // Adds a warning at `where` (or about the whole input when `where` is default).
  void Warn(const RecordLocation& where, const std::string& text);
  // Counts a rejected record and warns.
  void RejectRecord(const RecordLocation& where, const std::string& text);

  // Size of a binary input: lets the output vectors be reserved once, when the IMU is defined.
  void set_binary_input_bytes(std::int64_t bytes) { binary_input_bytes_ = bytes; }

  // The report being filled (the framing counters belong to the readers).
  ReadReport& report() { return log_.report; }

  // Finishes the log: pairs raw GYR/ACC samples, times CAM records that carry only GPS time,
  // folds the message counts into the report. Call once, after the last record.
  SensorLog Finish();

 private:
  struct PendingCamera {  // a CAM/TRIG record without logger time
    int gps_week = -1;
    double gps_tow_s = 0.0;
    int sequence = -1;
    std::string source;
    RecordLocation where;
  };
  struct RawSample {  // one GYR or ACC sample
    double t_log_s = 0.0;
    Eigen::Vector3d value = Eigen::Vector3d::Zero();
  };
  struct LastGps {  // the latest GPS record of an instance, for pairing GPA with it
    std::int64_t index = -1;
    double time_s = 0.0;
  };

  void AddUsedRecord(std::uint8_t type, const MessageBinding& binding, const RecordFields& fields,
                     const RecordLocation& where);
  void AddImu(std::uint8_t type, const MessageBinding& b, const RecordFields& f,
              const RecordLocation& where);
  void AddRaw(std::uint8_t type, const MessageBinding& b, const RecordFields& f,
              const RecordLocation& where);
  void AddGps(std::uint8_t type, const MessageBinding& b, const RecordFields& f,
              const RecordLocation& where);
  void AddGpa(std::uint8_t type, const MessageBinding& b, const RecordFields& f,
              const RecordLocation& where);
  void AddMag(std::uint8_t type, const MessageBinding& b, const RecordFields& f,
              const RecordLocation& where);
  void AddAtt(std::uint8_t type, const MessageBinding& b, const RecordFields& f,
              const RecordLocation& where);
  void AddCamera(std::uint8_t type, const MessageBinding& b, const RecordFields& f,
                 const RecordLocation& where);
  void AddParm(std::uint8_t type, const MessageBinding& b, const RecordFields& f,
               const RecordLocation& where);
  void AddFmtu(const MessageBinding& b, const RecordFields& f, const RecordLocation& where);
  void AddMult(const MessageBinding& b, const RecordFields& f);
  int InstanceOf(const MessageBinding& b, const RecordFields& f) const;
  // Rejects a record whose used values are not finite, naming the columns.
  void RejectNonFinite(std::uint8_t type, const MessageBinding& b, const RecordFields& f,
                       std::initializer_list<Role> roles, const RecordLocation& where);
  void CheckMultipliers(std::uint8_t type, const RecordLocation& where);
  void FlushCounts(std::uint8_t type);
  void MergeRawImu();
  void TimeCameraEvents();

  std::string source_;
  DataflashReadOptions options_;
  SensorLog log_;
  std::array<int, 256> lengths_{};
  std::array<std::int64_t, 256> counts_{};
  std::array<bool, 256> defined_{};
  std::array<MessageFormat, 256> formats_{};
  std::array<MessageBinding, 256> bindings_{};
  std::map<std::string, int, std::less<>> type_of_name_;
  std::map<char, double> multipliers_;       // from MULT records
  std::vector<std::vector<RawSample>> gyr_;  // by instance
  std::vector<std::vector<RawSample>> acc_;  // by instance
  std::vector<LastGps> last_gps_;            // by instance
  std::vector<PendingCamera> pending_cameras_;
  std::int64_t warning_count_ = 0;
  std::int64_t binary_input_bytes_ = 0;
};

}  // namespace boresight::dataflash
