#include "io/dataflash/dataflash_text_reader.h"

#include <charconv>
#include <iterator>
#include <vector>

#include "io/dataflash/dataflash_assembler.h"
#include "io/dataflash/dataflash_format.h"
#include "io/dataflash/dataflash_record.h"
#include "io/input_error.h"

namespace boresight {
namespace {

using dataflash::RecordLocation;

std::string_view Trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) {
    text.remove_prefix(1);
  }
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) {
    text.remove_suffix(1);
  }
  return text;
}

void Split(std::string_view line, std::vector<std::string_view>* fields) {
  fields->clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields->push_back(Trim(line.substr(start)));
      return;
    }
    fields->push_back(Trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

bool ParseInt(std::string_view text, int* value) {
  const auto [ptr, error] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return error == std::errc() && ptr == text.data() + text.size() && !text.empty();
}

}  // namespace

SensorLog ReadDataflashText(std::string_view text, const std::string& source,
                            const DataflashReadOptions& options) {
  if (text.empty()) {
    throw InputError(source, 0, "", "file is empty, a DataFlash text log was expected");
  }
  dataflash::DataflashAssembler assembler(source, options);
  ReadReport& report = assembler.report();
  report.bytes_read = static_cast<std::int64_t>(text.size());
  std::vector<std::string_view> fields;
  fields.reserve(64);
  std::string columns;
  bool seen_fmt = false;
  int preamble_lines = 0;
  int line_number = 0;
  std::size_t position = 0;
  while (position < text.size()) {
    const std::size_t line_start = position;
    std::size_t end = text.find('\n', position);
    const bool has_line_end = end != std::string_view::npos;
    if (!has_line_end) {
      end = text.size();
    }
    position = has_line_end ? end + 1 : end;
    ++line_number;
    const std::string_view line = Trim(text.substr(line_start, end - line_start));
    if (line.empty()) {
      continue;
    }
    Split(line, &fields);
    const std::string_view name = fields[0];
    const RecordLocation where{-1, line_number};
    if (!seen_fmt && name != "FMT") {
      ++preamble_lines;
      report.bytes_skipped += static_cast<std::int64_t>(position - line_start);
      continue;
    }
    seen_fmt = true;
    if (name == "FMT") {
      int type = 0;
      int length = 0;
      if (fields.size() < 5 || !ParseInt(fields[1], &type) || !ParseInt(fields[2], &length) ||
          type < 0 || type > 255) {
        assembler.RejectRecord(where,
                               "FMT line needs a type (0-255), a length, a name and a "
                               "format; line not used");
        continue;
      }
      columns.clear();
      for (std::size_t i = 5; i < fields.size(); ++i) {
        if (i > 5) {
          columns += ',';
        }
        columns += fields[i];
      }
      if (type == dataflash::kFmtType && columns.empty()) {
        columns = "Type,Length,Name,Format,Columns";  // some logs leave FMT's own columns out
      }
      assembler.DefineFormat(static_cast<std::uint8_t>(type), length, fields[3], fields[4], columns,
                             where);
      continue;
    }
    const int type = assembler.TypeOfName(name);
    if (type < 0) {
      assembler.RejectRecord(
          where, "message " + std::string(name) + " has no FMT definition; line not used");
      continue;
    }
    const dataflash::MessageFormat& format = *assembler.format(static_cast<std::uint8_t>(type));
    const std::size_t expected = format.format.size();
    if (fields.size() - 1 > expected && dataflash::IsTextChar(format.format.back())) {
      // The last field is text and holds commas: it runs to the end of the line.
      const char* first = fields[expected].data();
      fields[expected] = Trim(std::string_view(first, line.data() + line.size() - first));
      fields.resize(expected + 1);
    }
    if (fields.size() - 1 != expected) {
      const std::string problem = format.name + " has " + std::to_string(fields.size() - 1) +
                                  " values, its FMT defines " + std::to_string(expected);
      if (!has_line_end) {
        report.truncated_tail = true;
        report.truncated_tail_offset = static_cast<std::int64_t>(line_start);
        report.bytes_skipped += static_cast<std::int64_t>(position - line_start);
        assembler.Warn(where, "truncated tail: the last line lacks its line end and " + problem +
                                  "; end of data");
      } else {
        assembler.RejectRecord(where, problem + "; line not used");
      }
      continue;
    }
    assembler.AddRecord(
        static_cast<std::uint8_t>(type),
        dataflash::RecordFields::FromText(fields.data() + 1, static_cast<int>(expected)), where);
  }
  if (!seen_fmt) {
    throw InputError(source, 0, "", "no FMT line found (not a DataFlash text log?)");
  }
  if (preamble_lines > 0) {
    assembler.Warn(
        {}, "skipped " + std::to_string(preamble_lines) + " lines before the first FMT line");
  }
  return assembler.Finish();
}

SensorLog ReadDataflashText(std::istream& in, const std::string& source,
                            const DataflashReadOptions& options) {
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) {
    throw InputError(source, 0, "", "read error");
  }
  return ReadDataflashText(std::string_view(text), source, options);
}

}  // namespace boresight
