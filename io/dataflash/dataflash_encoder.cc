#include "io/dataflash/dataflash_encoder.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace boresight::dataflash {
namespace {

template <typename T>
void Store(std::uint8_t* bytes, T value) {
  std::memcpy(bytes, &value, sizeof(T));
}

template <typename T>
void StoreInteger(std::uint8_t* bytes, double rounded, char type) {
  if (!(rounded >= static_cast<double>(std::numeric_limits<T>::min()) &&
        rounded <= static_cast<double>(std::numeric_limits<T>::max()))) {
    throw std::out_of_range("DataFlash field '" + std::string(1, type) + "': value " +
                            std::to_string(rounded) + " does not fit");
  }
  Store<T>(bytes, static_cast<T>(rounded));
}

void StoreRounded(std::uint8_t* bytes, char type, double value) {
  const double rounded = std::nearbyint(value);
  switch (type) {
    case 'b':
      StoreInteger<std::int8_t>(bytes, rounded, type);
      break;
    case 'B':
    case 'M':
      StoreInteger<std::uint8_t>(bytes, rounded, type);
      break;
    case 'h':
    case 'c':
      StoreInteger<std::int16_t>(bytes, rounded, type);
      break;
    case 'H':
    case 'C':
      StoreInteger<std::uint16_t>(bytes, rounded, type);
      break;
    case 'i':
    case 'e':
    case 'L':
      StoreInteger<std::int32_t>(bytes, rounded, type);
      break;
    case 'I':
    case 'E':
      StoreInteger<std::uint32_t>(bytes, rounded, type);
      break;
    case 'q':
      StoreInteger<std::int64_t>(bytes, rounded, type);
      break;
    case 'Q':
      StoreInteger<std::uint64_t>(bytes, rounded, type);
      break;
    default:
      throw std::invalid_argument("DataFlash field '" + std::string(1, type) +
                                  "' is not an integer field");
  }
}

}  // namespace

DataflashEncoder::DataflashEncoder(std::vector<std::uint8_t>* out) : out_(out) {
  formats_[kFmtType] = FmtFormat();
  defined_[kFmtType] = true;
}

void DataflashEncoder::WriteFmtOfFmt() {
  const MessageFormat& fmt = FmtFormat();
  Begin(kFmtType)
      .Number(kFmtType)
      .Number(kFmtLengthBytes)
      .Text(fmt.name)
      .Text(fmt.format)
      .Text("Type,Length,Name,Format,Columns")
      .Finish();
}

void DataflashEncoder::Define(std::uint8_t type, std::string_view name, std::string_view format,
                              std::string_view columns) {
  if (type == kFmtType) {
    throw std::invalid_argument("DataFlash type 128 is FMT and cannot be redefined");
  }
  int length = kHeaderBytes;
  for (char c : format) {
    length += FieldSizeBytes(c);
  }
  std::string reason;
  std::optional<MessageFormat> definition =
      MakeMessageFormat(type, length, name, format, columns, &reason);
  if (!definition || name.size() > 4 || columns.size() > 64 || length > 255) {
    throw std::invalid_argument(
        "DataFlash definition of " + std::string(name) +
        " is invalid: " + (definition ? std::string("name, columns or length too long") : reason));
  }
  Begin(kFmtType).Number(type).Number(length).Text(name).Text(format).Text(columns).Finish();
  formats_[type] = std::move(*definition);
  defined_[type] = true;
}

DataflashEncoder::Record DataflashEncoder::Begin(std::uint8_t type) {
  if (!defined_[type]) {
    throw std::invalid_argument("DataFlash type " + std::to_string(type) + " is not defined");
  }
  return Record(this, &formats_[type]);
}

DataflashEncoder::Record::Record(DataflashEncoder* encoder, const MessageFormat* format)
    : encoder_(encoder), format_(format) {
  bytes_[0] = kHeadByte1;
  bytes_[1] = kHeadByte2;
  bytes_[2] = format->type;
}

char DataflashEncoder::Record::NextField(bool text) {
  if (field_ >= format_->format.size()) {
    throw std::logic_error("DataFlash " + format_->name + ": more fields than its format '" +
                           format_->format + "'");
  }
  const char type = format_->format[field_];
  if (IsTextChar(type) != text) {
    throw std::invalid_argument("DataFlash " + format_->name + " column " +
                                format_->columns[field_] + " is a " +
                                (IsTextChar(type) ? "text" : "numeric") + " field");
  }
  return type;
}

DataflashEncoder::Record& DataflashEncoder::Record::Number(double value) {
  const char type = NextField(false);
  std::uint8_t* field = bytes_.data() + format_->offset_bytes[field_];
  if (type == 'f') {
    Store<float>(field, static_cast<float>(value));
  } else if (type == 'd') {
    Store<double>(field, value);
  } else if (type == 'g' || type == 'a') {
    throw std::invalid_argument("DataFlash encoder does not write format character '" +
                                std::string(1, type) + "'");
  } else {
    // The inverse of FormatCharScale, exact: 1e7 for L, 100 for c C e E, 1 otherwise.
    const double inverse_scale = type == 'L' ? 1e7 : (FormatCharScale(type) == 1.0 ? 1.0 : 100.0);
    StoreRounded(field, type, value * inverse_scale);
  }
  ++field_;
  return *this;
}

DataflashEncoder::Record& DataflashEncoder::Record::Raw(std::int64_t raw) {
  const char type = NextField(false);
  if (type == 'f' || type == 'd' || type == 'g' || type == 'a') {
    throw std::invalid_argument("DataFlash Raw() needs an integer field");
  }
  StoreRounded(bytes_.data() + format_->offset_bytes[field_], type, static_cast<double>(raw));
  ++field_;
  return *this;
}

DataflashEncoder::Record& DataflashEncoder::Record::Text(std::string_view text) {
  const char type = NextField(true);
  const auto size = static_cast<std::size_t>(FieldSizeBytes(type));
  if (text.size() > size) {
    throw std::invalid_argument("DataFlash " + format_->name + " column " +
                                format_->columns[field_] + ": text '" + std::string(text) +
                                "' is longer than " + std::to_string(size) + " characters");
  }
  std::memcpy(bytes_.data() + format_->offset_bytes[field_], text.data(), text.size());
  ++field_;
  return *this;
}

void DataflashEncoder::Record::Finish() {
  if (field_ != format_->format.size()) {
    throw std::logic_error("DataFlash " + format_->name + ": " + std::to_string(field_) +
                           " fields given, its format '" + format_->format + "' has " +
                           std::to_string(format_->format.size()));
  }
  encoder_->out_->insert(encoder_->out_->end(), bytes_.begin(),
                         bytes_.begin() + format_->length_bytes);
}

}  // namespace boresight::dataflash
