// Options shared by the readers of the generic sensor CSVs (imu.csv, mag.csv, gnss.csv,
// triggers.csv; see docs/sensor_csv.md).
#pragma once

namespace boresight {

struct SensorCsvOptions {
  // A row whose t_log_s is smaller than that of a row above it: true sorts the rows into time order
  // (stable, and every such row is reported with its line); false rejects the file with an
  // InputError at the first such row.
  bool sort_out_of_order_rows = true;
  // Rows listed one by one per file and kind of finding (out of order, repeated time); further
  // ones are only counted in a summary warning.
  int max_listed_rows = 20;
};

}  // namespace boresight
