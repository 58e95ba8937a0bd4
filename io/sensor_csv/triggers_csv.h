// triggers.csv, the camera events (trigger commands or hot-shoe pulses) of loggers other than
// ArduPilot.
//
// Columns: t_log_s[,image]
//   t_log_s  the logger clock at the event, seconds (required)
//   image    the image file name (no folder) the logger assigns to the event; optional column,
//            a field may be empty (no name). A name may appear only once.
// Every event gets source "csv" and sequence -1. Syntax, unknown columns, time order and errors as
// for imu.csv (imu_csv.h, docs/sensor_csv.md); an image name with a folder or given twice throws
// InputError.
#pragma once

#include <filesystem>
#include <istream>
#include <ostream>
#include <span>
#include <string>

#include "calib/imu/sensor_log.h"
#include "io/sensor_csv/sensor_csv_options.h"

namespace boresight {

SensorLog ReadTriggersCsv(std::istream& in, const std::string& source_name,
                          const SensorCsvOptions& options = {});
SensorLog ReadTriggersCsv(const std::filesystem::path& path, const SensorCsvOptions& options = {});

// Writes t_log_s and, when any event has an image name, the image column. Throws
// std::invalid_argument for a non-finite time or an image name with a folder,
// std::runtime_error when the stream fails.
void WriteTriggersCsv(std::ostream& out, std::span<const TriggerEvent> events);

}  // namespace boresight
