// DataFlash message formats: the format characters, the FMT record's definition of a message type
// and ArduPilot's table of FMTU multiplier ids.
//
// An ArduPilot DataFlash record is the three header bytes `A3 95 <type>` followed by the packed,
// little-endian fields of its type's format string; nothing else frames it (no length prefix, no
// checksum). The FMT record (type 128, 89 bytes, format `BBnNZ`) defines each type's name, total
// length in bytes (header included), format string and comma-separated column names. Types are
// local to each log: readers look messages up by name.
//
// Format characters and their one scale (the format-character scaling this project uses):
//   b int8, B uint8, M uint8 (flight mode), h int16, H uint16, i int32, I uint32, q int64, Q
//   uint64, f float32, d float64, g float16 (IEEE binary16): value = raw c int16, C uint16, e
//   int32, E uint32: value = raw * 0.01 L int32: value = raw * 1e-7 (degrees of latitude or
//   longitude) n char[4], N char[16], Z char[64]: text, NUL-padded, not always NUL-terminated a
//   int16[32]: an array; it has no single numeric value (NaN)
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace boresight::dataflash {

inline constexpr std::uint8_t kHeadByte1 = 0xA3;
inline constexpr std::uint8_t kHeadByte2 = 0x95;
inline constexpr int kHeaderBytes = 3;
inline constexpr std::uint8_t kFmtType = 128;
inline constexpr int kFmtLengthBytes = 89;
// A format string has at most 16 characters (the FMT record's char[16]).
inline constexpr int kMaxFields = 16;

// Size in bytes of one field of format character `c`; 0 when `c` is not a format character.
int FieldSizeBytes(char c);
// The format character's own scale: 0.01 for c C e E, 1e-7 for L, 1 for every other character.
double FormatCharScale(char c);
// True for the text fields n, N and Z.
bool IsTextChar(char c);

// The multiplier an FMTU multiplier id stands for in ArduPilot's table ('F' = 1e-6, 'B' = 1e-2,
// ...); nullopt for '-' (no multiplier), '?' (not worked out) and ids the table does not have.
std::optional<double> StandardMultiplier(char id);

// One message type as an FMT record defines it, with the byte offset of every field.
struct MessageFormat {
  std::uint8_t type = 0;
  int length_bytes = 0;              // whole record, the 3 header bytes included
  std::string name;                  // e.g. "IMU", "GPS2"
  std::string format;                // one format character per field
  std::vector<std::string> columns;  // one name per field
  std::array<std::uint16_t, kMaxFields> offset_bytes{};  // from the start of the record
  std::string unit_ids;        // FMTU unit id per field, empty until an FMTU names this type
  std::string multiplier_ids;  // FMTU multiplier id per field, empty until an FMTU names it

  // Index of the column called `name`, -1 when there is none.
  [[nodiscard]] int FindColumn(std::string_view column) const;
};

// Builds and checks the definition of a message type. Returns nullopt and sets *reason when the
// name is empty, the format is empty, longer than 16 characters or has an unknown character, the
// number of columns differs from the number of format characters, or `length_bytes` is not
// 3 + the sum of the field sizes.
std::optional<MessageFormat> MakeMessageFormat(std::uint8_t type, int length_bytes,
                                               std::string_view name, std::string_view format,
                                               std::string_view columns, std::string* reason);

// The text of a fixed-size char field: its bytes up to the first NUL (all of them when there is
// none).
std::string_view FixedText(const std::uint8_t* bytes, int size_bytes);

// The fixed definition of FMT itself (type 128, 89 bytes, `BBnNZ`).
const MessageFormat& FmtFormat();

}  // namespace boresight::dataflash
