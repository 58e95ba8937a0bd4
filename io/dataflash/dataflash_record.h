// Access to the fields of one DataFlash record, binary or text, through FieldSlots.
//
// A FieldSlot locates one column of a message type (its index, byte offset and format character)
// and says how the stored value becomes a number in the unit the reader documents:
//   binary: value = raw * FormatCharScale(format character) * unit_factor
//   text:   value = printed value * unit_factor   (text logs print values already scaled by the
//                                                  format character, e.g. latitude in degrees)
// unit_factor turns the column's stored unit into the reader's unit, e.g. 1e-6 for TimeUS
// (microseconds to seconds) or 1e-3 for MAG's milligauss (to gauss). No other scaling exists.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string_view>

#include "io/dataflash/dataflash_format.h"

namespace boresight::dataflash {

struct FieldSlot {
  int index = -1;                  // column index in the message, -1 when the column is absent
  std::uint16_t offset_bytes = 0;  // byte offset in a binary record
  char type = 0;                   // format character
  double unit_factor = 1.0;        // stored unit (after format-character scaling) -> reader unit
  double binary_scale = 1.0;       // FormatCharScale(type) * unit_factor

  [[nodiscard]] bool present() const { return index >= 0; }
};

// The slot of column `index` of `format` (index -1 gives an absent slot).
FieldSlot MakeSlot(const MessageFormat& format, int index, double unit_factor);

// Decodes an IEEE 754 binary16 value.
double HalfToDouble(std::uint16_t bits);

// The fields of one record. Holds pointers only: the record bytes or text fields must outlive it.
class RecordFields {
 public:
  // A binary record; `record` points at its first header byte.
  static RecordFields FromBinary(const std::uint8_t* record) {
    RecordFields fields;
    fields.record_ = record;
    return fields;
  }
  // A text record; `values` are its fields after the message name, trimmed.
  static RecordFields FromText(const std::string_view* values, int count) {
    RecordFields fields;
    fields.text_ = values;
    fields.text_count_ = count;
    return fields;
  }

  // The slot's value in the reader's unit; NaN when the slot is absent, the field is text or an
  // array, or a text field is not a number.
  [[nodiscard]] double Number(const FieldSlot& slot) const {
    if (!slot.present()) {
      return std::numeric_limits<double>::quiet_NaN();
    }
    if (record_ != nullptr) {
      return RawBinary(record_ + slot.offset_bytes, slot.type) * slot.binary_scale;
    }
    return TextNumber(slot.index) * slot.unit_factor;
  }

  // The slot's value as text: the characters of a text field up to its first NUL, or the printed
  // field of a text record. Empty when the slot is absent.
  [[nodiscard]] std::string_view Text(const FieldSlot& slot) const;

  // The raw value of a binary field before any scaling (NaN for text and array fields).
  static double RawBinary(const std::uint8_t* field, char type) {
    switch (type) {
      case 'b':
        return static_cast<double>(Load<std::int8_t>(field));
      case 'B':
      case 'M':
        return static_cast<double>(Load<std::uint8_t>(field));
      case 'h':
      case 'c':
        return static_cast<double>(Load<std::int16_t>(field));
      case 'H':
      case 'C':
        return static_cast<double>(Load<std::uint16_t>(field));
      case 'i':
      case 'e':
      case 'L':
        return static_cast<double>(Load<std::int32_t>(field));
      case 'I':
      case 'E':
        return static_cast<double>(Load<std::uint32_t>(field));
      case 'q':
        return static_cast<double>(Load<std::int64_t>(field));
      case 'Q':
        return static_cast<double>(Load<std::uint64_t>(field));
      case 'f':
        return static_cast<double>(Load<float>(field));
      case 'd':
        return Load<double>(field);
      case 'g':
        return HalfToDouble(Load<std::uint16_t>(field));
      default:
        return std::numeric_limits<double>::quiet_NaN();
    }
  }

 private:
  RecordFields() = default;

  template <typename T>
  static T Load(const std::uint8_t* bytes) {
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }

  [[nodiscard]] double TextNumber(int index) const;

  const std::uint8_t* record_ = nullptr;
  const std::string_view* text_ = nullptr;
  int text_count_ = 0;
};

}  // namespace boresight::dataflash
