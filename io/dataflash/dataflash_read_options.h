// Options of the DataFlash readers (binary .bin and text .log).
#pragma once

namespace boresight {

struct DataflashReadOptions {
  // Build the IMU samples of an instance from its GYR and ACC records (timed by SampleUS) instead
  // of its IMU records, when the log has both GYR and ACC for that instance.
  bool prefer_raw_imu = true;
  // A GYR sample is paired with the ACC samples around it only when they are at most this far
  // apart (s); other GYR samples are not used (and counted).
  double max_raw_imu_gap_s = 0.05;
  // Warnings listed in ReadReport::warnings; every count in the report stays exact beyond it.
  int max_listed_warnings = 200;
};

// Throws std::invalid_argument naming the field when an option is out of range
// (max_raw_imu_gap_s must be positive and finite, max_listed_warnings non-negative).
void CheckDataflashReadOptions(const DataflashReadOptions& options);

}  // namespace boresight
