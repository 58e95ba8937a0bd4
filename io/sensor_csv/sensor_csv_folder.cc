#include "io/sensor_csv/sensor_csv_folder.h"

#include <utility>

#include "io/input_error.h"
#include "io/sensor_csv/gnss_csv.h"
#include "io/sensor_csv/imu_csv.h"
#include "io/sensor_csv/triggers_csv.h"

namespace boresight {
namespace {

void MergeReport(const ReadReport& part, ReadReport* total) {
  total->bytes_read += part.bytes_read;
  total->records_read += part.records_read;
  total->bad_records += part.bad_records;
  for (const auto& [name, count] : part.messages_by_name) total->messages_by_name[name] += count;
  total->warnings.insert(total->warnings.end(), part.warnings.begin(), part.warnings.end());
}

}  // namespace

SensorLog ReadSensorCsvFolder(const std::filesystem::path& folder,
                              const SensorCsvOptions& options) {
  if (!std::filesystem::is_directory(folder)) {
    throw InputError(folder.string(), 0, "", "not a folder");
  }
  SensorLog log;
  log.report.source = folder.string();
  int files_read = 0;
  auto read = [&](const char* name, auto reader, auto member) {
    const std::filesystem::path path = folder / name;
    if (!std::filesystem::exists(path)) return;
    SensorLog part = reader(path, options);
    log.*member = std::move(part.*member);
    MergeReport(part.report, &log.report);
    ++files_read;
  };
  using PathReader = SensorLog (*)(const std::filesystem::path&, const SensorCsvOptions&);
  read("imu.csv", static_cast<PathReader>(&ReadImuCsv), &SensorLog::imu);
  read("mag.csv", static_cast<PathReader>(&ReadMagCsv), &SensorLog::mag);
  read("gnss.csv", static_cast<PathReader>(&ReadGnssCsv), &SensorLog::gnss);
  read("triggers.csv", static_cast<PathReader>(&ReadTriggersCsv), &SensorLog::triggers);
  if (files_read == 0) {
    throw InputError(folder.string(), 0, "",
                     "none of imu.csv, mag.csv, gnss.csv, triggers.csv is in this folder");
  }
  return log;
}

}  // namespace boresight
