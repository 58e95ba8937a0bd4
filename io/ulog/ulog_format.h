// The message formats of a PX4 ULog file (its FORMAT 'F' records) and where each field lies in a
// logged DATA record.
//
// A format is the text `name:type field;type[N] field;...`: `type` is a basic type (int8_t ..
// uint64_t, float, double, bool, char) or the name of another format (nested, possibly defined
// later in the file, never circular); `[N]` makes a fixed-size array. Fields are packed without
// alignment, in the order written. Fields whose name starts with `_padding` carry no data; a
// trailing one may be left out of a DATA record. Sizes and offsets are in bytes. No frames or
// physical units: the field names say them (`gyro_rad`, `accelerometer_m_s2`).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace boresight::ulog {

enum class BasicType {
  kInt8,
  kUint8,
  kInt16,
  kUint16,
  kInt32,
  kUint32,
  kInt64,
  kUint64,
  kFloat,
  kDouble,
  kBool,
  kChar,
  kNested,  // another format, named by Field::type_name
};

// The basic type spelled `name` ("float", "uint8_t"); nullopt for any other name.
std::optional<BasicType> BasicTypeFromName(std::string_view name);
// Size in bytes of a basic type (0 for kNested).
int BasicTypeSizeBytes(BasicType type);
// True for the integer types (bool and char excluded).
bool IsIntegerType(BasicType type);

// A format text that breaks the syntax above, or a format set that cannot be laid out (unknown
// nested type, circular nesting). what() says which format and field.
class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Field {
  std::string type_name;  // as written, without the array suffix: "float", "esc_report"
  BasicType type = BasicType::kUint8;
  int array_length = 1;   // elements; 1 for a scalar
  bool is_array = false;  // written as type[N]
  std::string name;
  bool is_padding = false;  // the name starts with "_padding"
};

struct Format {
  std::string name;
  std::vector<Field> fields;  // in the order of the text
};

// Parses the text of a FORMAT record. Throws FormatError (bad name or type, missing ':', a field
// without a name, an array length that is not a positive integer, a duplicate field name).
Format ParseFormat(std::string_view text);

// Where one field (or one element of an array field) lies in a record of some format.
struct FieldLocation {
  int offset_bytes = 0;
  BasicType type = BasicType::kUint8;  // never kNested: locations name basic values
  int array_length = 1;                // elements from offset_bytes on (1 after an index)
};

// Reads the basic value `index` of a located field from a record as a double (integers up to
// 2^53 exactly). Returns nullopt when the record is too short for it or index is out of range.
std::optional<double> ReadNumber(std::span<const std::uint8_t> record, const FieldLocation& field,
                                 int index = 0);
// The 64-bit unsigned integer of a located uint64_t/int64_t field (timestamps), exactly.
std::optional<std::uint64_t> ReadUint64(std::span<const std::uint8_t> record,
                                        const FieldLocation& field);

// All formats of one log, laid out on demand (sizes and offsets are cached).
class FormatSet {
 public:
  // Adds a format; returns false (and keeps the first) when one of that name exists.
  bool Add(Format format);
  [[nodiscard]] bool Contains(const std::string& name) const;
  [[nodiscard]] const Format* Find(const std::string& name) const;
  [[nodiscard]] const std::map<std::string, Format>& formats() const { return formats_; }

  // Size in bytes of a record of format `name`, nested formats included. Throws FormatError for
  // an unknown format, an unknown nested type or circular nesting.
  int SizeBytes(const std::string& name) const;
  // Bytes a DATA record may leave out: the size of the last field when it is padding, else 0.
  int TrailingPaddingBytes(const std::string& name) const;
  // The field at `path` in format `name`: field names joined by '.', each optionally indexed,
  // e.g. "gyro_rad", "gyro_rad[2]", "esc[1].esc_rpm". nullopt when there is no such basic field
  // (a nested field itself has no location). Throws FormatError as SizeBytes.
  std::optional<FieldLocation> Locate(const std::string& name, std::string_view path) const;

 private:
  struct Layout {
    int size_bytes = 0;
    std::vector<int> offsets_bytes;  // one per field
  };
  const Layout& LayoutOf(const std::string& name, std::vector<std::string>* stack) const;

  std::map<std::string, Format> formats_;
  mutable std::map<std::string, Layout> layouts_;
};

}  // namespace boresight::ulog
