// Shared steps of the generic sensor CSV readers and writers: parsing the table with a byte count
// and the header checks, reporting unknown columns, putting rows into time order (t_log_s) with
// every out-of-order or repeated time reported by line, and the checked number text of the writers.
#pragma once

#include <istream>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "calib/imu/sensor_log.h"
#include "io/csv_table.h"
#include "io/sensor_csv/sensor_csv_options.h"

namespace boresight::sensor_csv_internal {

// Parses `in` with CsvTable. Sets report->source and bytes_read, and records_read to the number of
// data rows; appends a warning for every column not in `known_columns`, and one when the file has a
// header but no data rows. Throws InputError for an empty file (naming `expected_header`).
CsvTable ParseSensorCsv(std::istream& in, const std::string& source_name,
                        std::string_view expected_header,
                        std::span<const std::string_view> known_columns, ReadReport* report);

// The row indices in time order (a stable sort by t_log_s). Rows earlier than a row above them and
// rows repeating the previous row's time are reported as warnings naming their line, the column
// t_log_s and the row they conflict with. With options.sort_out_of_order_rows false, the first
// out-of-order row throws InputError instead.
std::vector<int> TimeOrder(const CsvTable& table, int t_column, const std::vector<double>& t_log_s,
                           const SensorCsvOptions& options, ReadReport* report);

// The column names joined by ',' ("t_log_s,mag_x_gauss,...").
std::string HeaderText(std::span<const std::string_view> columns);

// The shortest round-trip text of `value`; throws std::invalid_argument naming `what` when it is
// not finite.
std::string FiniteText(double value, const char* what);

// Throws std::runtime_error naming `what` when the stream has failed.
void CheckWritten(const std::ostream& out, const char* what);

// The elements of `items` in the order of `order`.
template <typename T>
std::vector<T> Reordered(std::vector<T> items, const std::vector<int>& order) {
  std::vector<T> result;
  result.reserve(items.size());
  for (int index : order) result.push_back(std::move(items[index]));
  return result;
}

}  // namespace boresight::sensor_csv_internal
