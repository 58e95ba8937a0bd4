#include "io/sensor_csv/sensor_csv_table.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "io/input_error.h"
#include "io/number_text.h"

namespace boresight::sensor_csv_internal {
namespace {

// Lists up to `max_listed` warnings one by one and counts the rest in one summary.
class ListedWarnings {
 public:
  ListedWarnings(ReadReport* report, int max_listed) : report_(report), max_listed_(max_listed) {}
  void Add(std::string warning) {
    ++count_;
    if (count_ <= max_listed_) report_->warnings.push_back(std::move(warning));
  }
  void Summarise(const std::string& source, const std::string& what) const {
    if (count_ > max_listed_) {
      report_->warnings.push_back(
          InputError::Format(source, 0, "column t_log_s",
                             std::to_string(count_) + " rows " + what + " (the first " +
                                 std::to_string(max_listed_) + " are listed)"));
    }
  }
  [[nodiscard]] int count() const { return count_; }

 private:
  ReadReport* report_;
  int max_listed_;
  int count_ = 0;
};

}  // namespace

CsvTable ParseSensorCsv(std::istream& in, const std::string& source_name,
                        std::string_view expected_header,
                        std::span<const std::string_view> known_columns, ReadReport* report) {
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream text_in(text);
  CsvTable table = CsvTable::Parse(text_in, source_name);
  report->source = source_name;
  report->bytes_read = static_cast<std::int64_t>(text.size());
  if (!table.has_header()) {
    throw InputError(source_name, 0, "",
                     "file is empty: expected the header " + std::string(expected_header));
  }
  for (const std::string& name : table.UnknownColumns(known_columns)) {
    report->warnings.push_back(InputError::Format(source_name, table.header_line(),
                                                  "column " + name, "unknown column, ignored"));
  }
  if (table.num_rows() == 0) {
    report->warnings.push_back(InputError::Format(source_name, table.header_line(), "",
                                                  "no data rows (the file has a header only)"));
  }
  report->records_read = table.num_rows();
  return table;
}

std::vector<int> TimeOrder(const CsvTable& table, int t_column, const std::vector<double>& t_log_s,
                           const SensorCsvOptions& options, ReadReport* report) {
  ListedWarnings out_of_order(report, options.max_listed_rows);
  ListedWarnings repeated(report, options.max_listed_rows);
  int latest_row = -1;  // the row with the largest time so far
  for (int row = 0; row < static_cast<int>(t_log_s.size()); ++row) {
    if (latest_row >= 0 && t_log_s[row] < t_log_s[latest_row]) {
      const std::string reason = FormatDouble(t_log_s[row]) + " s is earlier than " +
                                 FormatDouble(t_log_s[latest_row]) + " s on line " +
                                 std::to_string(table.row_line(latest_row));
      if (!options.sort_out_of_order_rows) {
        throw table.ErrorAt(row, t_column, reason + " (times must not decrease)");
      }
      out_of_order.Add(
          table.ErrorAt(row, t_column, reason + "; rows sorted into time order").what());
      continue;
    }
    if (row > 0 && t_log_s[row] == t_log_s[row - 1]) {
      repeated.Add(table
                       .ErrorAt(row, t_column,
                                "the same time as line " + std::to_string(table.row_line(row - 1)) +
                                    "; both rows kept")
                       .what());
    }
    latest_row = row;
  }
  out_of_order.Summarise(table.source_name(), "out of time order, sorted");
  repeated.Summarise(table.source_name(), "repeat the time of the row above, kept");
  std::vector<int> order(t_log_s.size());
  std::iota(order.begin(), order.end(), 0);
  if (out_of_order.count() > 0) {
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return t_log_s[a] < t_log_s[b]; });
  }
  return order;
}

std::string HeaderText(std::span<const std::string_view> columns) {
  std::string header;
  for (std::string_view column : columns) {
    if (!header.empty()) header += ',';
    header += column;
  }
  return header;
}

std::string FiniteText(double value, const char* what) {
  if (!std::isfinite(value)) throw std::invalid_argument(std::string(what) + " is not finite");
  return FormatDouble(value);
}

void CheckWritten(const std::ostream& out, const char* what) {
  if (!out) throw std::runtime_error(std::string(what) + ": writing to the stream failed");
}

}  // namespace boresight::sensor_csv_internal
