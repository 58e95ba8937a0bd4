// CsvTable: a small, strict CSV reader that remembers where every row came from.
//
// Syntax (RFC 4180 with two additions for hand-written files):
// - Fields are separated by ','. Spaces and tabs around a field are removed.
// - A field may be enclosed in double quotes; inside, '""' stands for one '"', and commas and line
//   breaks are part of the field. Text inside quotes is kept exactly (spaces included).
// - Lines that are blank, or whose first non-blank character is '#', are skipped (outside quotes).
// - Line ends may be LF, CRLF or CR; a UTF-8 byte order mark at the start is ignored.
// - The first record is the header: unique, non-empty column names. Every other record must have
//   exactly as many fields as the header.
// Columns are found by name, so their order is free. Rows keep the 1-based line number their record
// starts on, and every typed accessor throws an InputError naming the source, that line, the
// column and the reason, e.g. "observations.csv:17: column u_px: 'abc' is not a number".
// The table holds text only: units and frames belong to the column names the callers define.
#pragma once

#include <istream>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/input_error.h"

namespace boresight {

class CsvTable {
 public:
  // Reads all of `in`. `source_name` (usually the file name) appears in every error message.
  // Throws InputError on a syntax error (unterminated quote, text after a closing quote, a quote
  // inside an unquoted field), a bad header (empty or duplicate column name) or a record with the
  // wrong number of fields. An input without any record gives a table without header.
  static CsvTable Parse(std::istream& in, std::string source_name);

  [[nodiscard]] const std::string& source_name() const { return source_name_; }
  // False when the input held no record at all (empty, or only blank and comment lines).
  [[nodiscard]] bool has_header() const { return header_line_ > 0; }
  // Line of the header record; 0 without header.
  [[nodiscard]] int header_line() const { return header_line_; }
  [[nodiscard]] const std::vector<std::string>& column_names() const { return column_names_; }
  // Number of data rows (records after the header).
  [[nodiscard]] int num_rows() const { return static_cast<int>(rows_.size()); }
  // 1-based line on which data row `row` (0-based) starts.
  [[nodiscard]] int row_line(int row) const { return rows_.at(row).line; }

  // Index of the column called `name`, if there is one.
  [[nodiscard]] std::optional<int> FindColumn(std::string_view name) const;
  // Index of the column called `name`; throws InputError at the header line when it is missing
  // ("column x_m: missing required column (the header has: id, y_m, z_m)").
  [[nodiscard]] int RequireColumn(std::string_view name) const;
  // Names of the columns that are not in `known`, in header order.
  [[nodiscard]] std::vector<std::string> UnknownColumns(
      std::span<const std::string_view> known) const;

  // The field text (quotes removed, surrounding blanks trimmed).
  [[nodiscard]] const std::string& Text(int row, int column) const;
  // The field text; throws InputError when the field is empty.
  [[nodiscard]] const std::string& NonEmptyText(int row, int column) const;
  // The field as a finite double (see number_text.h); throws InputError otherwise.
  [[nodiscard]] double Number(int row, int column) const;
  // The field as a finite double > 0; throws InputError otherwise.
  [[nodiscard]] double PositiveNumber(int row, int column) const;

  // The error for data row `row` and `column` ("source:line: column name: reason").
  [[nodiscard]] InputError ErrorAt(int row, int column, std::string reason) const;
  // The error for the header line and `column`.
  [[nodiscard]] InputError HeaderErrorAt(std::string_view column_name, std::string reason) const;

 private:
  struct Row {
    int line = 0;
    std::vector<std::string> fields;
  };

  CsvTable() = default;
  [[nodiscard]] std::string ColumnKey(int column) const;

  std::string source_name_;
  int header_line_ = 0;
  std::vector<std::string> column_names_;
  std::vector<Row> rows_;
};

}  // namespace boresight
