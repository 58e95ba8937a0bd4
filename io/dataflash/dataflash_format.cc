#include "io/dataflash/dataflash_format.h"

#include <cstring>

namespace boresight::dataflash {

int FieldSizeBytes(char c) {
  switch (c) {
    case 'b':
    case 'B':
    case 'M':
      return 1;
    case 'h':
    case 'H':
    case 'c':
    case 'C':
    case 'g':
      return 2;
    case 'i':
    case 'I':
    case 'e':
    case 'E':
    case 'L':
    case 'f':
    case 'n':
      return 4;
    case 'q':
    case 'Q':
    case 'd':
      return 8;
    case 'N':
      return 16;
    case 'Z':
    case 'a':
      return 64;
    default:
      return 0;
  }
}

double FormatCharScale(char c) {
  switch (c) {
    case 'c':
    case 'C':
    case 'e':
    case 'E':
      return 0.01;
    case 'L':
      return 1e-7;
    default:
      return 1.0;
  }
}

bool IsTextChar(char c) { return c == 'n' || c == 'N' || c == 'Z'; }

std::optional<double> StandardMultiplier(char id) {
  switch (id) {
    case '2':
      return 1e2;
    case '1':
      return 1e1;
    case '0':
      return 1e0;
    case 'A':
      return 1e-1;
    case 'B':
      return 1e-2;
    case 'C':
      return 1e-3;
    case 'D':
      return 1e-4;
    case 'E':
      return 1e-5;
    case 'F':
      return 1e-6;
    case 'G':
      return 1e-7;
    case 'I':
      return 1e-9;
    case '!':
      return 3.6;
    case '/':
      return 3600.0;
    default:
      return std::nullopt;
  }
}

int MessageFormat::FindColumn(std::string_view column) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == column) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

namespace {

std::vector<std::string> SplitColumns(std::string_view text) {
  std::vector<std::string> columns;
  if (text.empty()) {
    return columns;
  }
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    std::string_view column = text.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    while (!column.empty() && column.front() == ' ') {
      column.remove_prefix(1);
    }
    while (!column.empty() && column.back() == ' ') {
      column.remove_suffix(1);
    }
    columns.emplace_back(column);
    if (comma == std::string_view::npos) {
      break;
    }
    start = comma + 1;
  }
  return columns;
}

}  // namespace

std::optional<MessageFormat> MakeMessageFormat(std::uint8_t type, int length_bytes,
                                               std::string_view name, std::string_view format,
                                               std::string_view columns, std::string* reason) {
  if (name.empty()) {
    *reason = "the message name is empty";
    return std::nullopt;
  }
  if (format.empty() || format.size() > static_cast<std::size_t>(kMaxFields)) {
    *reason = "format '" + std::string(format) + "' must have 1 to 16 characters";
    return std::nullopt;
  }
  MessageFormat result;
  result.type = type;
  result.length_bytes = length_bytes;
  result.name = std::string(name);
  result.format = std::string(format);
  result.columns = SplitColumns(columns);
  int offset = kHeaderBytes;
  for (std::size_t i = 0; i < format.size(); ++i) {
    const int size = FieldSizeBytes(format[i]);
    if (size == 0) {
      *reason = "format '" + result.format + "' has the unknown character '" +
                std::string(1, format[i]) + "'";
      return std::nullopt;
    }
    result.offset_bytes[i] = static_cast<std::uint16_t>(offset);
    offset += size;
  }
  if (result.columns.size() != format.size()) {
    *reason = "format '" + result.format + "' has " + std::to_string(format.size()) +
              " fields but " + std::to_string(result.columns.size()) + " column names";
    return std::nullopt;
  }
  if (offset != length_bytes) {
    *reason = "length " + std::to_string(length_bytes) + " does not match format '" +
              result.format + "' (" + std::to_string(offset) + " bytes with the header)";
    return std::nullopt;
  }
  return result;
}

std::string_view FixedText(const std::uint8_t* bytes, int size_bytes) {
  const void* nul = std::memchr(bytes, 0, static_cast<std::size_t>(size_bytes));
  const std::size_t length = nul == nullptr ? static_cast<std::size_t>(size_bytes)
                                            : static_cast<const std::uint8_t*>(nul) - bytes;
  return {reinterpret_cast<const char*>(bytes), length};
}

const MessageFormat& FmtFormat() {
  static const MessageFormat format = [] {
    std::string reason;
    return *MakeMessageFormat(kFmtType, kFmtLengthBytes, "FMT", "BBnNZ",
                              "Type,Length,Name,Format,Columns", &reason);
  }();
  return format;
}

}  // namespace boresight::dataflash
