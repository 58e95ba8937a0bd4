#include "io/csv_table.h"

#include <algorithm>
#include <iterator>
#include <utility>

#include "io/number_text.h"

namespace boresight {
namespace {

bool IsBlank(char c) { return c == ' ' || c == '\t'; }
bool IsLineEnd(char c) { return c == '\n' || c == '\r'; }

// Name of a column for messages: "column u_px", or "column 3" (1-based) when it has no name.
std::string KeyOf(const std::vector<std::string>& names, size_t column) {
  if (column < names.size() && !names[column].empty()) return "column " + names[column];
  return "column " + std::to_string(column + 1);
}

// Splits the text into records, counting lines.
class RecordReader {
 public:
  RecordReader(std::string text, const std::string& source)
      : text_(std::move(text)), source_(source) {
    if (text_.starts_with("\xEF\xBB\xBF")) pos_ = 3;
  }

  // Reads the next record into *line and *fields; false at the end of the input. `names` are the
  // column names used in error messages (empty while reading the header).
  bool Next(const std::vector<std::string>& names, int* line, std::vector<std::string>* fields) {
    if (!SkipBlankAndCommentLines()) return false;
    *line = line_;
    fields->clear();
    while (true) {
      const size_t column = fields->size();
      SkipBlanks();
      std::string field;
      if (pos_ < text_.size() && text_[pos_] == '"') {
        field = ReadQuoted(KeyOf(names, column));
        SkipBlanks();
        if (pos_ < text_.size() && text_[pos_] != ',' && !IsLineEnd(text_[pos_])) {
          throw InputError(
              source_, line_, KeyOf(names, column),
              "unexpected character '" + std::string(1, text_[pos_]) + "' after the closing quote");
        }
      } else {
        field = ReadUnquoted(KeyOf(names, column));
      }
      fields->push_back(std::move(field));
      if (pos_ < text_.size() && text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      ConsumeLineEnd();
      return true;
    }
  }

 private:
  // Moves to the first character of the next record; false when there is none.
  bool SkipBlankAndCommentLines() {
    while (pos_ < text_.size()) {
      size_t first = pos_;
      while (first < text_.size() && IsBlank(text_[first])) ++first;
      if (first == text_.size()) {
        pos_ = first;
        return false;
      }
      if (IsLineEnd(text_[first])) {
        pos_ = first;
        ConsumeLineEnd();
        continue;
      }
      if (text_[first] == '#') {
        pos_ = first;
        while (pos_ < text_.size() && !IsLineEnd(text_[pos_])) ++pos_;
        ConsumeLineEnd();
        continue;
      }
      return true;
    }
    return false;
  }

  void SkipBlanks() {
    while (pos_ < text_.size() && IsBlank(text_[pos_])) ++pos_;
  }

  // Consumes one LF, CRLF or CR (if there is one) and counts the line. Returns what it consumed.
  std::string_view ConsumeLineEnd() {
    if (pos_ >= text_.size() || !IsLineEnd(text_[pos_])) return {};
    const size_t start = pos_;
    if (text_[pos_] == '\r' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '\n') ++pos_;
    ++pos_;
    ++line_;
    return std::string_view(text_).substr(start, pos_ - start);
  }

  // Reads a field that starts with '"' up to its closing quote.
  std::string ReadQuoted(const std::string& key) {
    const int open_line = line_;
    ++pos_;
    std::string field;
    while (true) {
      if (pos_ >= text_.size()) {
        throw InputError(source_, open_line, key,
                         "unterminated quoted field (the quote opened on this line is never "
                         "closed)");
      }
      const char c = text_[pos_];
      if (c == '"') {
        if (pos_ + 1 < text_.size() && text_[pos_ + 1] == '"') {
          field += '"';
          pos_ += 2;
          continue;
        }
        ++pos_;
        return field;
      }
      if (IsLineEnd(c)) {
        field += ConsumeLineEnd();
        continue;
      }
      field += c;
      ++pos_;
    }
  }

  // Reads a field without quotes up to the next ',' or line end, trimming trailing blanks.
  std::string ReadUnquoted(const std::string& key) {
    const size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != ',' && !IsLineEnd(text_[pos_])) {
      if (text_[pos_] == '"') {
        throw InputError(source_, line_, key,
                         "a '\"' inside a field that does not start with one; enclose the whole "
                         "field in double quotes and write an inner quote as \"\"");
      }
      ++pos_;
    }
    size_t end = pos_;
    while (end > start && IsBlank(text_[end - 1])) --end;
    return text_.substr(start, end - start);
  }

  std::string text_;
  const std::string& source_;
  size_t pos_ = 0;
  int line_ = 1;
};

}  // namespace

CsvTable CsvTable::Parse(std::istream& in, std::string source_name) {
  CsvTable table;
  table.source_name_ = std::move(source_name);
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw InputError(table.source_name_, 0, "", "read error");
  RecordReader reader(std::move(text), table.source_name_);

  int line = 0;
  std::vector<std::string> fields;
  if (!reader.Next({}, &line, &fields)) return table;
  for (size_t column = 0; column < fields.size(); ++column) {
    const std::string key = "column " + std::to_string(column + 1);
    if (fields[column].empty())
      throw InputError(table.source_name_, line, key, "empty column name");
    const auto first = std::find(fields.begin(), fields.begin() + column, fields[column]);
    if (first != fields.begin() + column) {
      throw InputError(table.source_name_, line, "column " + fields[column],
                       "duplicate column name (columns " +
                           std::to_string(first - fields.begin() + 1) + " and " +
                           std::to_string(column + 1) + ")");
    }
  }
  table.header_line_ = line;
  table.column_names_ = fields;

  const size_t num_columns = table.column_names_.size();
  while (reader.Next(table.column_names_, &line, &fields)) {
    if (fields.size() < num_columns) {
      throw InputError(table.source_name_, line, KeyOf(table.column_names_, fields.size()),
                       "missing: the row has " + std::to_string(fields.size()) +
                           " fields, the header " + std::to_string(num_columns));
    }
    if (fields.size() > num_columns) {
      throw InputError(table.source_name_, line, KeyOf(table.column_names_, num_columns),
                       "the row has " + std::to_string(fields.size()) + " fields, the header " +
                           std::to_string(num_columns));
    }
    table.rows_.push_back(Row{line, std::move(fields)});
    fields = {};
  }
  return table;
}

std::optional<int> CsvTable::FindColumn(std::string_view name) const {
  const auto it = std::find(column_names_.begin(), column_names_.end(), name);
  if (it == column_names_.end()) return std::nullopt;
  return static_cast<int>(it - column_names_.begin());
}

int CsvTable::RequireColumn(std::string_view name) const {
  if (const std::optional<int> column = FindColumn(name)) return *column;
  std::string names;
  for (const std::string& existing : column_names_) {
    if (!names.empty()) names += ", ";
    names += existing;
  }
  throw HeaderErrorAt(name, "missing required column (the header has: " + names + ")");
}

std::vector<std::string> CsvTable::UnknownColumns(std::span<const std::string_view> known) const {
  std::vector<std::string> unknown;
  for (const std::string& name : column_names_) {
    if (std::find(known.begin(), known.end(), name) == known.end()) unknown.push_back(name);
  }
  return unknown;
}

const std::string& CsvTable::Text(int row, int column) const {
  return rows_.at(row).fields.at(column);
}

const std::string& CsvTable::NonEmptyText(int row, int column) const {
  const std::string& text = Text(row, column);
  if (text.empty()) throw ErrorAt(row, column, "empty, a value is required");
  return text;
}

double CsvTable::Number(int row, int column) const {
  double value = 0.0;
  std::string reason;
  if (!ParseFiniteDouble(Text(row, column), &value, &reason)) throw ErrorAt(row, column, reason);
  return value;
}

double CsvTable::PositiveNumber(int row, int column) const {
  const double value = Number(row, column);
  if (!(value > 0.0)) {
    throw ErrorAt(row, column, "must be positive, got " + Text(row, column));
  }
  return value;
}

InputError CsvTable::ErrorAt(int row, int column, std::string reason) const {
  return InputError(source_name_, row_line(row), ColumnKey(column), std::move(reason));
}

InputError CsvTable::HeaderErrorAt(std::string_view column_name, std::string reason) const {
  return InputError(source_name_, header_line_, "column " + std::string(column_name),
                    std::move(reason));
}

std::string CsvTable::ColumnKey(int column) const {
  return KeyOf(column_names_, static_cast<size_t>(column));
}

}  // namespace boresight
