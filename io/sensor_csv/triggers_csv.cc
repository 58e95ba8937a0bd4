#include "io/sensor_csv/triggers_csv.h"

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "io/csv_write.h"
#include "io/input_file.h"
#include "io/sensor_csv/sensor_csv_table.h"

namespace boresight {
namespace {

using sensor_csv_internal::CheckWritten;
using sensor_csv_internal::FiniteText;
using sensor_csv_internal::ParseSensorCsv;
using sensor_csv_internal::Reordered;
using sensor_csv_internal::TimeOrder;

constexpr std::array<std::string_view, 2> kColumns = {"t_log_s", "image"};

bool HasFolder(std::string_view name) {
  return name.find_first_of("/\\") != std::string_view::npos;
}

}  // namespace

SensorLog ReadTriggersCsv(std::istream& in, const std::string& source_name,
                          const SensorCsvOptions& options) {
  SensorLog log;
  const CsvTable table = ParseSensorCsv(in, source_name, "t_log_s[,image]", kColumns, &log.report);
  const int t_column = table.RequireColumn("t_log_s");
  const std::optional<int> image_column = table.FindColumn("image");
  std::vector<TriggerEvent> events(table.num_rows());
  std::vector<double> times(table.num_rows());
  std::map<std::string, int> line_by_image;
  for (int row = 0; row < table.num_rows(); ++row) {
    TriggerEvent& event = events[row];
    event.t_log_s = times[row] = table.Number(row, t_column);
    event.source = "csv";
    if (!image_column) continue;
    event.image = table.Text(row, *image_column);
    if (event.image.empty()) continue;
    if (HasFolder(event.image)) {
      throw table.ErrorAt(row, *image_column,
                          "'" + event.image + "' has a folder; give the file name only");
    }
    const auto [it, inserted] = line_by_image.emplace(event.image, table.row_line(row));
    if (!inserted) {
      throw table.ErrorAt(row, *image_column,
                          "image '" + event.image + "' already has an event (line " +
                              std::to_string(it->second) + ")");
    }
  }
  log.triggers =
      Reordered(std::move(events), TimeOrder(table, t_column, times, options, &log.report));
  log.report.messages_by_name["trigger"] = static_cast<std::int64_t>(log.triggers.size());
  return log;
}

SensorLog ReadTriggersCsv(const std::filesystem::path& path, const SensorCsvOptions& options) {
  std::ifstream in = OpenInputFile(path);
  return ReadTriggersCsv(in, path.string(), options);
}

void WriteTriggersCsv(std::ostream& out, std::span<const TriggerEvent> events) {
  const bool with_image = std::any_of(
      events.begin(), events.end(), [](const TriggerEvent& event) { return !event.image.empty(); });
  out << "# triggers.csv: t_log_s logger clock [s] of each camera event"
      << (with_image ? "; image file name\n" : "\n");
  std::vector<std::string> fields = {"t_log_s"};
  if (with_image) fields.emplace_back("image");
  WriteCsvRecord(out, fields);
  for (const TriggerEvent& event : events) {
    fields[0] = FiniteText(event.t_log_s, "t_log_s");
    if (with_image) {
      if (HasFolder(event.image)) {
        throw std::invalid_argument("image name '" + event.image + "' has a folder");
      }
      fields[1] = event.image;
    }
    WriteCsvRecord(out, fields);
  }
  CheckWritten(out, "triggers.csv");
}

}  // namespace boresight
