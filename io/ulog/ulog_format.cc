#include "io/ulog/ulog_format.h"

#include <algorithm>
#include <charconv>
#include <limits>
#include <set>
#include <utility>

#include "io/ulog/ulog_bytes.h"

namespace boresight::ulog {
namespace {

struct BasicTypeName {
  std::string_view name;
  BasicType type;
  int size_bytes;
};

constexpr BasicTypeName kBasicTypes[] = {
    {"int8_t", BasicType::kInt8, 1},   {"uint8_t", BasicType::kUint8, 1},
    {"int16_t", BasicType::kInt16, 2}, {"uint16_t", BasicType::kUint16, 2},
    {"int32_t", BasicType::kInt32, 4}, {"uint32_t", BasicType::kUint32, 4},
    {"int64_t", BasicType::kInt64, 8}, {"uint64_t", BasicType::kUint64, 8},
    {"float", BasicType::kFloat, 4},   {"double", BasicType::kDouble, 8},
    {"bool", BasicType::kBool, 1},     {"char", BasicType::kChar, 1},
};

bool IsNameChar(char c, bool allow_dash_slash) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         (allow_dash_slash && (c == '-' || c == '/'));
}

bool IsValidName(std::string_view name, bool allow_dash_slash) {
  return !name.empty() && std::all_of(name.begin(), name.end(),
                                      [&](char c) { return IsNameChar(c, allow_dash_slash); });
}

std::string_view Trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\0')) {
    text.remove_suffix(1);
  }
  return text;
}

// Parses a decimal integer >= minimum (digits only) into *value.
bool ParseIntAtLeast(std::string_view text, int minimum, int* value) {
  if (text.empty() || text.front() == '-' || text.front() == '+') return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return error == std::errc() && end == text.data() + text.size() && *value >= minimum;
}

Field ParseField(std::string_view format_name, std::string_view text) {
  const auto fail = [&](const std::string& reason) -> FormatError {
    return FormatError("format '" + std::string(format_name) + "', field '" + std::string(text) +
                       "': " + reason);
  };
  const std::size_t space = text.find(' ');
  if (space == std::string_view::npos) throw fail("expected 'type name'");
  std::string_view type = Trim(text.substr(0, space));
  const std::string_view name = Trim(text.substr(space + 1));
  Field field;
  const std::size_t bracket = type.find('[');
  if (bracket != std::string_view::npos) {
    if (type.back() != ']') throw fail("array type without closing ']'");
    if (!ParseIntAtLeast(type.substr(bracket + 1, type.size() - bracket - 2), 1,
                         &field.array_length)) {
      throw fail("array length is not a positive integer");
    }
    field.is_array = true;
    type = type.substr(0, bracket);
  }
  if (!IsValidName(type, true)) throw fail("invalid type name");
  if (!IsValidName(name, false)) throw fail("invalid field name");
  field.type_name = std::string(type);
  field.type = BasicTypeFromName(type).value_or(BasicType::kNested);
  field.name = std::string(name);
  field.is_padding = name.starts_with("_padding");
  return field;
}

}  // namespace

std::optional<BasicType> BasicTypeFromName(std::string_view name) {
  for (const BasicTypeName& basic : kBasicTypes) {
    if (basic.name == name) return basic.type;
  }
  return std::nullopt;
}

int BasicTypeSizeBytes(BasicType type) {
  for (const BasicTypeName& basic : kBasicTypes) {
    if (basic.type == type) return basic.size_bytes;
  }
  return 0;
}

bool IsIntegerType(BasicType type) {
  switch (type) {
    case BasicType::kInt8:
    case BasicType::kUint8:
    case BasicType::kInt16:
    case BasicType::kUint16:
    case BasicType::kInt32:
    case BasicType::kUint32:
    case BasicType::kInt64:
    case BasicType::kUint64:
      return true;
    default:
      return false;
  }
}

Format ParseFormat(std::string_view text) {
  text = Trim(text);
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos) {
    throw FormatError("format '" + std::string(text.substr(0, 60)) + "': no ':' after the name");
  }
  Format format;
  const std::string_view name = text.substr(0, colon);
  if (!IsValidName(name, true) || BasicTypeFromName(name)) {
    throw FormatError("format '" + std::string(name) + "': invalid message name");
  }
  format.name = std::string(name);
  std::string_view rest = text.substr(colon + 1);
  std::set<std::string> names;
  while (!rest.empty()) {
    const std::size_t semicolon = rest.find(';');
    const std::string_view piece = Trim(rest.substr(0, semicolon));
    rest = semicolon == std::string_view::npos ? std::string_view() : rest.substr(semicolon + 1);
    if (piece.empty()) continue;
    Field field = ParseField(name, piece);
    if (!names.insert(field.name).second) {
      throw FormatError("format '" + format.name + "': field '" + field.name + "' appears twice");
    }
    format.fields.push_back(std::move(field));
  }
  if (format.fields.empty()) throw FormatError("format '" + format.name + "': no fields");
  return format;
}

std::optional<double> ReadNumber(std::span<const std::uint8_t> record, const FieldLocation& field,
                                 int index) {
  if (index < 0 || index >= field.array_length) return std::nullopt;
  const int size = BasicTypeSizeBytes(field.type);
  const std::size_t offset = static_cast<std::size_t>(field.offset_bytes) +
                             static_cast<std::size_t>(index) * static_cast<std::size_t>(size);
  if (size == 0 || offset + static_cast<std::size_t>(size) > record.size()) return std::nullopt;
  const std::uint8_t* bytes = record.data() + offset;
  switch (field.type) {
    case BasicType::kInt8:
      return LoadLittleEndian<std::int8_t>(bytes);
    case BasicType::kUint8:
    case BasicType::kChar:
      return LoadLittleEndian<std::uint8_t>(bytes);
    case BasicType::kBool:
      return LoadLittleEndian<std::uint8_t>(bytes) != 0 ? 1.0 : 0.0;
    case BasicType::kInt16:
      return LoadLittleEndian<std::int16_t>(bytes);
    case BasicType::kUint16:
      return LoadLittleEndian<std::uint16_t>(bytes);
    case BasicType::kInt32:
      return LoadLittleEndian<std::int32_t>(bytes);
    case BasicType::kUint32:
      return LoadLittleEndian<std::uint32_t>(bytes);
    case BasicType::kInt64:
      return static_cast<double>(LoadLittleEndian<std::int64_t>(bytes));
    case BasicType::kUint64:
      return static_cast<double>(LoadLittleEndian<std::uint64_t>(bytes));
    case BasicType::kFloat:
      return LoadLittleEndian<float>(bytes);
    case BasicType::kDouble:
      return LoadLittleEndian<double>(bytes);
    case BasicType::kNested:
      break;
  }
  return std::nullopt;
}

std::optional<std::uint64_t> ReadUint64(std::span<const std::uint8_t> record,
                                        const FieldLocation& field) {
  if (field.type != BasicType::kUint64 && field.type != BasicType::kInt64) return std::nullopt;
  const std::size_t offset = static_cast<std::size_t>(field.offset_bytes);
  if (offset + 8 > record.size()) return std::nullopt;
  return LoadLittleEndian<std::uint64_t>(record.data() + offset);
}

bool FormatSet::Add(Format format) {
  if (formats_.count(format.name) != 0) return false;
  std::string name = format.name;
  formats_.emplace(std::move(name), std::move(format));
  layouts_.clear();
  return true;
}

bool FormatSet::Contains(const std::string& name) const { return formats_.count(name) != 0; }

const Format* FormatSet::Find(const std::string& name) const {
  const auto it = formats_.find(name);
  return it == formats_.end() ? nullptr : &it->second;
}

const FormatSet::Layout& FormatSet::LayoutOf(const std::string& name,
                                             std::vector<std::string>* stack) const {
  if (const auto cached = layouts_.find(name); cached != layouts_.end()) return cached->second;
  const Format* format = Find(name);
  if (format == nullptr) throw FormatError("format '" + name + "' is not defined");
  if (std::find(stack->begin(), stack->end(), name) != stack->end()) {
    std::string chain;
    for (const std::string& entry : *stack) chain += entry + " -> ";
    throw FormatError("circular nesting of formats: " + chain + name);
  }
  stack->push_back(name);
  Layout layout;
  std::int64_t offset = 0;
  for (const Field& field : format->fields) {
    layout.offsets_bytes.push_back(static_cast<int>(offset));
    std::int64_t element_size = 0;
    if (field.type == BasicType::kNested) {
      if (!Contains(field.type_name)) {
        throw FormatError("format '" + name + "', field '" + field.name + "': type '" +
                          field.type_name + "' is not defined");
      }
      element_size = LayoutOf(field.type_name, stack).size_bytes;
    } else {
      element_size = BasicTypeSizeBytes(field.type);
    }
    offset += element_size * field.array_length;
    if (offset > std::numeric_limits<std::uint16_t>::max()) {
      throw FormatError("format '" + name + "' is larger than a ULog record can be (65535 bytes)");
    }
  }
  layout.size_bytes = static_cast<int>(offset);
  stack->pop_back();
  return layouts_.emplace(name, std::move(layout)).first->second;
}

int FormatSet::SizeBytes(const std::string& name) const {
  std::vector<std::string> stack;
  return LayoutOf(name, &stack).size_bytes;
}

int FormatSet::TrailingPaddingBytes(const std::string& name) const {
  std::vector<std::string> stack;
  const Layout& layout = LayoutOf(name, &stack);
  const Format& format = *Find(name);
  if (format.fields.empty() || !format.fields.back().is_padding) return 0;
  return layout.size_bytes - layout.offsets_bytes.back();
}

std::optional<FieldLocation> FormatSet::Locate(const std::string& name,
                                               std::string_view path) const {
  std::string current = name;
  int base_offset = 0;
  while (true) {
    const std::size_t dot = path.find('.');
    std::string_view part = path.substr(0, dot);
    int index = -1;
    if (const std::size_t bracket = part.find('['); bracket != std::string_view::npos) {
      if (part.back() != ']' ||
          !ParseIntAtLeast(part.substr(bracket + 1, part.size() - bracket - 2), 0, &index)) {
        return std::nullopt;
      }
      part = part.substr(0, bracket);
    }
    std::vector<std::string> stack;
    const Layout& layout = LayoutOf(current, &stack);
    const Format& format = *Find(current);
    const auto it = std::find_if(format.fields.begin(), format.fields.end(),
                                 [&](const Field& field) { return field.name == part; });
    if (it == format.fields.end()) return std::nullopt;
    const Field& field = *it;
    if (index >= field.array_length) return std::nullopt;
    const int offset = base_offset + layout.offsets_bytes[it - format.fields.begin()];
    const int element_size = field.type == BasicType::kNested
                                 ? LayoutOf(field.type_name, &stack).size_bytes
                                 : BasicTypeSizeBytes(field.type);
    const int element_offset = offset + std::max(index, 0) * element_size;
    if (dot == std::string_view::npos) {
      if (field.type == BasicType::kNested) return std::nullopt;
      FieldLocation location;
      location.offset_bytes = element_offset;
      location.type = field.type;
      location.array_length = index >= 0 ? 1 : field.array_length;
      return location;
    }
    if (field.type != BasicType::kNested) return std::nullopt;
    if (field.is_array && index < 0) return std::nullopt;  // an array of formats needs an index
    current = field.type_name;
    base_offset = element_offset;
    path = path.substr(dot + 1);
  }
}

}  // namespace boresight::ulog
