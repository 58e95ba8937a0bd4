// DataflashEncoder: writes DataFlash binary records (FMT definitions and records of any defined
// type) into a byte buffer, checking every value against its format character.
//
// Numbers are given in the unit after format-character scaling (see dataflash_format.h): degrees
// for `L`, units (not hundredths) for c C e E, the raw value for every other character. Integer
// fields are rounded to the nearest integer; a value that does not fit its field throws
// std::out_of_range. Text fields take at most their size in characters (n 4, N 16, Z 64) and are
// NUL-padded; longer text throws std::invalid_argument.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "io/dataflash/dataflash_format.h"

namespace boresight::dataflash {

class DataflashEncoder {
 public:
  // One record being built: add every field in format order, then Finish().
  class Record {
   public:
    // A numeric field (see the class comment for units and rounding).
    Record& Number(double value);
    // An integer field given as its raw stored value (no format-character scaling), e.g. the
    // INT32_MIN "unknown" of GPA.AEl. Throws std::out_of_range when it does not fit.
    Record& Raw(std::int64_t raw);
    // A text field.
    Record& Text(std::string_view text);
    // Appends the record to the encoder's buffer. Throws std::logic_error when fields are missing.
    void Finish();

   private:
    friend class DataflashEncoder;
    Record(DataflashEncoder* encoder, const MessageFormat* format);
    char NextField(bool text);

    DataflashEncoder* encoder_;
    const MessageFormat* format_;
    std::size_t field_ = 0;
    std::array<std::uint8_t, 256> bytes_{};
  };

  // Appends to *out, which must outlive the encoder. FMT (type 128) is defined from the start
  // (call WriteFmtOfFmt to put its own FMT record into the log, as ArduPilot does).
  explicit DataflashEncoder(std::vector<std::uint8_t>* out);

  // Writes the FMT record that defines FMT itself.
  void WriteFmtOfFmt();
  // Writes the FMT record defining `type` and remembers the definition. Throws
  // std::invalid_argument when the definition is invalid (MakeMessageFormat) or type is 128.
  void Define(std::uint8_t type, std::string_view name, std::string_view format,
              std::string_view columns);
  // Starts a record of a defined type. Throws std::invalid_argument when `type` has no definition.
  Record Begin(std::uint8_t type);

 private:
  std::vector<std::uint8_t>* out_;
  std::array<MessageFormat, 256> formats_{};
  std::array<bool, 256> defined_{};
};

}  // namespace boresight::dataflash
