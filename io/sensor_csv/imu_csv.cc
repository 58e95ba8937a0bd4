#include "io/sensor_csv/imu_csv.h"

#include <array>
#include <string_view>
#include <vector>

#include "io/csv_write.h"
#include "io/input_file.h"
#include "io/sensor_csv/sensor_csv_table.h"

namespace boresight {
namespace {

using sensor_csv_internal::CheckWritten;
using sensor_csv_internal::FiniteText;
using sensor_csv_internal::HeaderText;
using sensor_csv_internal::ParseSensorCsv;
using sensor_csv_internal::Reordered;
using sensor_csv_internal::TimeOrder;

constexpr std::array<std::string_view, 7> kImuColumns = {
    "t_log_s",      "gyro_x_rad_s", "gyro_y_rad_s", "gyro_z_rad_s",
    "accel_x_m_s2", "accel_y_m_s2", "accel_z_m_s2"};
constexpr std::array<std::string_view, 4> kMagColumns = {"t_log_s", "mag_x_gauss", "mag_y_gauss",
                                                         "mag_z_gauss"};

template <size_t N>
std::array<int, N> RequireColumns(const CsvTable& table,
                                  const std::array<std::string_view, N>& names) {
  std::array<int, N> columns{};
  for (size_t i = 0; i < N; ++i) columns[i] = table.RequireColumn(names[i]);
  return columns;
}

}  // namespace

SensorLog ReadImuCsv(std::istream& in, const std::string& source_name,
                     const SensorCsvOptions& options) {
  SensorLog log;
  const CsvTable table =
      ParseSensorCsv(in, source_name, HeaderText(kImuColumns), kImuColumns, &log.report);
  const std::array<int, 7> columns = RequireColumns(table, kImuColumns);
  std::vector<ImuSample> samples(table.num_rows());
  std::vector<double> times(table.num_rows());
  for (int row = 0; row < table.num_rows(); ++row) {
    ImuSample& sample = samples[row];
    sample.t_log_s = times[row] = table.Number(row, columns[0]);
    for (int axis = 0; axis < 3; ++axis) {
      sample.gyro_in_imu_rad_s[axis] = table.Number(row, columns[1 + axis]);
      sample.accel_in_imu_m_s2[axis] = table.Number(row, columns[4 + axis]);
    }
  }
  log.imu =
      Reordered(std::move(samples), TimeOrder(table, columns[0], times, options, &log.report));
  log.report.messages_by_name["imu"] = static_cast<std::int64_t>(log.imu.size());
  return log;
}

SensorLog ReadImuCsv(const std::filesystem::path& path, const SensorCsvOptions& options) {
  std::ifstream in = OpenInputFile(path);
  return ReadImuCsv(in, path.string(), options);
}

SensorLog ReadMagCsv(std::istream& in, const std::string& source_name,
                     const SensorCsvOptions& options) {
  SensorLog log;
  const CsvTable table =
      ParseSensorCsv(in, source_name, HeaderText(kMagColumns), kMagColumns, &log.report);
  const std::array<int, 4> columns = RequireColumns(table, kMagColumns);
  std::vector<MagSample> samples(table.num_rows());
  std::vector<double> times(table.num_rows());
  for (int row = 0; row < table.num_rows(); ++row) {
    MagSample& sample = samples[row];
    sample.t_log_s = times[row] = table.Number(row, columns[0]);
    for (int axis = 0; axis < 3; ++axis) {
      sample.mag_in_imu_gauss[axis] = table.Number(row, columns[1 + axis]);
    }
  }
  log.mag =
      Reordered(std::move(samples), TimeOrder(table, columns[0], times, options, &log.report));
  log.report.messages_by_name["mag"] = static_cast<std::int64_t>(log.mag.size());
  return log;
}

SensorLog ReadMagCsv(const std::filesystem::path& path, const SensorCsvOptions& options) {
  std::ifstream in = OpenInputFile(path);
  return ReadMagCsv(in, path.string(), options);
}

void WriteImuCsv(std::ostream& out, std::span<const ImuSample> samples) {
  out << "# imu.csv: t_log_s logger clock [s]; gyro [rad/s] and specific force [m/s^2] in the imu "
         "frame (x forward, y right, z down)\n";
  const std::vector<std::string> header(kImuColumns.begin(), kImuColumns.end());
  WriteCsvRecord(out, header);
  std::vector<std::string> fields(7);
  for (const ImuSample& sample : samples) {
    fields[0] = FiniteText(sample.t_log_s, "t_log_s");
    for (int axis = 0; axis < 3; ++axis) {
      fields[1 + axis] = FiniteText(sample.gyro_in_imu_rad_s[axis], "gyro_in_imu_rad_s");
      fields[4 + axis] = FiniteText(sample.accel_in_imu_m_s2[axis], "accel_in_imu_m_s2");
    }
    WriteCsvRecord(out, fields);
  }
  CheckWritten(out, "imu.csv");
}

void WriteMagCsv(std::ostream& out, std::span<const MagSample> samples) {
  out << "# mag.csv: t_log_s logger clock [s]; magnetic field [gauss] in the imu frame (x forward, "
         "y right, z down)\n";
  const std::vector<std::string> header(kMagColumns.begin(), kMagColumns.end());
  WriteCsvRecord(out, header);
  std::vector<std::string> fields(4);
  for (const MagSample& sample : samples) {
    fields[0] = FiniteText(sample.t_log_s, "t_log_s");
    for (int axis = 0; axis < 3; ++axis) {
      fields[1 + axis] = FiniteText(sample.mag_in_imu_gauss[axis], "mag_in_imu_gauss");
    }
    WriteCsvRecord(out, fields);
  }
  CheckWritten(out, "mag.csv");
}

}  // namespace boresight
