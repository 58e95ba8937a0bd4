#include "io/dataflash/dataflash_record.h"

#include <charconv>

namespace boresight::dataflash {

FieldSlot MakeSlot(const MessageFormat& format, int index, double unit_factor) {
  FieldSlot slot;
  if (index < 0 || index >= static_cast<int>(format.format.size())) {
    return slot;
  }
  slot.index = index;
  slot.offset_bytes = format.offset_bytes[static_cast<std::size_t>(index)];
  slot.type = format.format[static_cast<std::size_t>(index)];
  slot.unit_factor = unit_factor;
  slot.binary_scale = FormatCharScale(slot.type) * unit_factor;
  return slot;
}

double HalfToDouble(std::uint16_t bits) {
  const int sign = (bits >> 15) & 1;
  const int exponent = (bits >> 10) & 0x1f;
  const int mantissa = bits & 0x3ff;
  double value = 0.0;
  if (exponent == 0) {
    value = std::ldexp(static_cast<double>(mantissa), -24);
  } else if (exponent == 31) {
    value = mantissa == 0 ? std::numeric_limits<double>::infinity()
                          : std::numeric_limits<double>::quiet_NaN();
  } else {
    value = std::ldexp(static_cast<double>(mantissa + 1024), exponent - 25);
  }
  return sign != 0 ? -value : value;
}

std::string_view RecordFields::Text(const FieldSlot& slot) const {
  if (!slot.present()) {
    return {};
  }
  if (record_ != nullptr) {
    if (!IsTextChar(slot.type)) {
      return {};
    }
    return FixedText(record_ + slot.offset_bytes, FieldSizeBytes(slot.type));
  }
  return slot.index < text_count_ ? text_[slot.index] : std::string_view();
}

double RecordFields::TextNumber(int index) const {
  if (index >= text_count_) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  std::string_view text = text_[index];
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
  }
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || ptr != end || text.empty()) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return value;
}

}  // namespace boresight::dataflash
