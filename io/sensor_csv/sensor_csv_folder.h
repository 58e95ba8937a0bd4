// Reading a folder of generic sensor CSVs (imu.csv, mag.csv, gnss.csv, triggers.csv) into one
// SensorLog. Files that are absent are skipped; each present file is read as its own reader does
// (imu_csv.h, gnss_csv.h, triggers_csv.h).
#pragma once

#include <filesystem>

#include "calib/imu/sensor_log.h"
#include "io/sensor_csv/sensor_csv_options.h"

namespace boresight {

// The merged report has source = the folder, bytes_read and records_read summed, the record counts
// of every file in messages_by_name and every file's warnings (each names its file). Throws
// InputError when `folder` is not a folder or holds none of the four files, and whatever a reader
// throws for a bad file.
SensorLog ReadSensorCsvFolder(const std::filesystem::path& folder,
                              const SensorCsvOptions& options = {});

}  // namespace boresight
