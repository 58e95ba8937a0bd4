#include "io/sensor_csv/gnss_csv.h"

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "io/csv_write.h"
#include "io/input_file.h"
#include "io/number_text.h"
#include "io/sensor_csv/sensor_csv_table.h"

namespace boresight {
namespace {

using sensor_csv_internal::CheckWritten;
using sensor_csv_internal::FiniteText;
using sensor_csv_internal::HeaderText;
using sensor_csv_internal::ParseSensorCsv;
using sensor_csv_internal::Reordered;
using sensor_csv_internal::TimeOrder;

constexpr std::array<std::string_view, 8> kColumns = {"t_log_s",   "gps_week", "gps_tow_s",
                                                      "lat_deg",   "lon_deg",  "h_ellipsoid_m",
                                                      "h_sigma_m", "v_sigma_m"};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSecondsPerWeek = 604800.0;

// The number in an optional column, NaN when the column is absent or the field empty.
double OptionalNumber(const CsvTable& table, int row, std::optional<int> column) {
  if (!column || table.Text(row, *column).empty()) return kNaN;
  return table.Number(row, *column);
}

double RangedNumber(const CsvTable& table, int row, int column, double low, double high) {
  const double value = table.Number(row, column);
  if (value < low || value > high) {
    throw table.ErrorAt(
        row, column,
        FormatDouble(value) + " is outside " + FormatDouble(low) + ".." + FormatDouble(high));
  }
  return value;
}

// Reads gps_week and gps_tow_s of a row: both given, or both empty (no GPS time).
void ReadGpsTime(const CsvTable& table, int row, std::optional<int> week_column,
                 std::optional<int> tow_column, GnssSample* sample) {
  if (!week_column || !tow_column) return;
  const bool has_week = !table.Text(row, *week_column).empty();
  const bool has_tow = !table.Text(row, *tow_column).empty();
  if (!has_week && !has_tow) return;
  if (has_week != has_tow) {
    throw table.ErrorAt(row, has_week ? *tow_column : *week_column,
                        "empty while the other GPS time column of this row is given: give "
                        "gps_week and gps_tow_s together or leave both empty");
  }
  std::string reason;
  int week = 0;
  if (!ParseInt(table.Text(row, *week_column), &week, &reason)) {
    throw table.ErrorAt(row, *week_column, reason);
  }
  if (week < 0) throw table.ErrorAt(row, *week_column, std::to_string(week) + " is negative");
  const double tow = table.Number(row, *tow_column);
  if (tow < 0.0 || tow >= kSecondsPerWeek) {
    throw table.ErrorAt(row, *tow_column, FormatDouble(tow) + " is outside 0..<604800");
  }
  sample->gps_week = week;
  sample->gps_tow_s = tow;
}

double Sigma(const CsvTable& table, int row, std::optional<int> column) {
  const double sigma = OptionalNumber(table, row, column);
  if (!std::isnan(sigma) && !(sigma > 0.0)) {
    throw table.ErrorAt(row, *column, "must be positive, got " + FormatDouble(sigma));
  }
  return sigma;
}

std::string OptionalText(double value) {
  return std::isnan(value) ? "" : FiniteText(value, "value");
}

std::string SigmaText(double sigma, const char* what) {
  if (std::isnan(sigma)) return "";
  if (!(sigma > 0.0) || !std::isfinite(sigma)) {
    throw std::invalid_argument(std::string(what) + " must be positive and finite, got " +
                                FormatDouble(sigma));
  }
  return FormatDouble(sigma);
}

}  // namespace

SensorLog ReadGnssCsv(std::istream& in, const std::string& source_name,
                      const SensorCsvOptions& options) {
  SensorLog log;
  const CsvTable table =
      ParseSensorCsv(in, source_name, HeaderText(kColumns), kColumns, &log.report);
  const int t_column = table.RequireColumn("t_log_s");
  const std::optional<int> week_column = table.FindColumn("gps_week");
  const std::optional<int> tow_column = table.FindColumn("gps_tow_s");
  if (week_column.has_value() != tow_column.has_value()) {
    throw table.HeaderErrorAt(week_column ? "gps_tow_s" : "gps_week",
                              "missing: gps_week and gps_tow_s come together");
  }
  const int lat_column = table.RequireColumn("lat_deg");
  const int lon_column = table.RequireColumn("lon_deg");
  const int h_column = table.RequireColumn("h_ellipsoid_m");
  const std::optional<int> h_sigma_column = table.FindColumn("h_sigma_m");
  const std::optional<int> v_sigma_column = table.FindColumn("v_sigma_m");

  std::vector<GnssSample> samples(table.num_rows());
  std::vector<double> times(table.num_rows());
  for (int row = 0; row < table.num_rows(); ++row) {
    GnssSample& sample = samples[row];
    sample.t_log_s = times[row] = table.Number(row, t_column);
    ReadGpsTime(table, row, week_column, tow_column, &sample);
    sample.lat_deg = RangedNumber(table, row, lat_column, -90.0, 90.0);
    sample.lon_deg = RangedNumber(table, row, lon_column, -180.0, 180.0);
    sample.h_ellipsoid_m = OptionalNumber(table, row, h_column);
    sample.h_sigma_m = Sigma(table, row, h_sigma_column);
    sample.v_sigma_m = Sigma(table, row, v_sigma_column);
    sample.fix_type = std::isnan(sample.h_ellipsoid_m) ? 2 : 3;
    sample.h_msl_m = kNaN;
    sample.hdop = kNaN;
    sample.velocity_in_ned_m_s.setConstant(kNaN);
    sample.ground_speed_m_s = kNaN;
    sample.course_over_ground_rad = kNaN;
  }
  log.gnss = Reordered(std::move(samples), TimeOrder(table, t_column, times, options, &log.report));
  log.report.messages_by_name["gnss"] = static_cast<std::int64_t>(log.gnss.size());
  return log;
}

SensorLog ReadGnssCsv(const std::filesystem::path& path, const SensorCsvOptions& options) {
  std::ifstream in = OpenInputFile(path);
  return ReadGnssCsv(in, path.string(), options);
}

void WriteGnssCsv(std::ostream& out, std::span<const GnssSample> samples) {
  out << "# gnss.csv: t_log_s logger clock [s]; GPS week and seconds of week; WGS84 lat/lon [deg], "
         "ellipsoidal height [m]; 1-sigma horizontal/vertical [m]\n";
  const std::vector<std::string> header(kColumns.begin(), kColumns.end());
  WriteCsvRecord(out, header);
  std::vector<std::string> fields(8);
  for (const GnssSample& sample : samples) {
    fields[0] = FiniteText(sample.t_log_s, "t_log_s");
    if (sample.gps_week >= 0) {
      fields[1] = std::to_string(sample.gps_week);
      fields[2] = FiniteText(sample.gps_tow_s, "gps_tow_s");
    } else {
      fields[1].clear();
      fields[2].clear();
    }
    fields[3] = FiniteText(sample.lat_deg, "lat_deg");
    fields[4] = FiniteText(sample.lon_deg, "lon_deg");
    fields[5] = OptionalText(sample.h_ellipsoid_m);
    fields[6] = SigmaText(sample.h_sigma_m, "h_sigma_m");
    fields[7] = SigmaText(sample.v_sigma_m, "v_sigma_m");
    WriteCsvRecord(out, fields);
  }
  CheckWritten(out, "gnss.csv");
}

}  // namespace boresight
