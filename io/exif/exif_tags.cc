#include "io/exif/exif_tags.h"

#include <utility>

#include "io/input_error.h"
#include "io/number_text.h"

namespace boresight::exif_internal {
namespace {

std::string TypeAndCount(const Exiv2::Exifdatum& datum) {
  const char* type_name = datum.typeName();
  return std::string(type_name != nullptr ? type_name : "unknown type") + " x" +
         std::to_string(datum.count());
}

std::string Trimmed(const std::string& text) {
  const size_t end = text.find_last_not_of(std::string(" \t\r\n\0", 5));
  if (end == std::string::npos) return "";
  const size_t begin = text.find_first_not_of(" \t\r\n");
  return text.substr(begin, end + 1 - begin);
}

}  // namespace

ExifTags::ExifTags(const Exiv2::ExifData& data, std::string source,
                   std::vector<std::string>* warnings)
    : data_(data), source_(std::move(source)), warnings_(warnings) {}

const Exiv2::Exifdatum* ExifTags::Find(std::string_view key) const {
  for (const Exiv2::Exifdatum& datum : data_) {
    if (datum.key() == key) return &datum;
  }
  return nullptr;
}

bool ExifTags::HasKeyWithPrefix(std::string_view prefix) const {
  for (const Exiv2::Exifdatum& datum : data_) {
    if (datum.key().starts_with(prefix)) return true;
  }
  return false;
}

void ExifTags::Warn(std::string_view key, const std::string& reason) const {
  warnings_->push_back(InputError::Format(source_, 0, std::string(key), reason));
}

std::optional<std::string> ExifTags::Text(std::string_view key) const {
  const Exiv2::Exifdatum* datum = Find(key);
  if (datum == nullptr) return std::nullopt;
  if (datum->typeId() != Exiv2::asciiString) {
    Warn(key, "is " + TypeAndCount(*datum) + ", expected Ascii text; ignored");
    return std::nullopt;
  }
  return Trimmed(datum->toString());
}

std::optional<std::vector<double>> ExifTags::Rationals(std::string_view key, size_t count) const {
  const Exiv2::Exifdatum* datum = Find(key);
  if (datum == nullptr) return std::nullopt;
  std::vector<std::pair<double, double>> fractions;
  if (const auto* unsigned_value = dynamic_cast<const Exiv2::URationalValue*>(&datum->value())) {
    for (const Exiv2::URational& r : unsigned_value->value_)
      fractions.emplace_back(r.first, r.second);
  } else if (const auto* signed_value =
                 dynamic_cast<const Exiv2::RationalValue*>(&datum->value())) {
    for (const Exiv2::Rational& r : signed_value->value_) fractions.emplace_back(r.first, r.second);
  } else {
    Warn(key, "is " + TypeAndCount(*datum) + ", expected " + std::to_string(count) +
                  " rational(s); ignored");
    return std::nullopt;
  }
  if (fractions.size() != count) {
    Warn(key, "has " + std::to_string(fractions.size()) + " rational(s), expected " +
                  std::to_string(count) + "; ignored");
    return std::nullopt;
  }
  std::vector<double> values;
  for (size_t i = 0; i < fractions.size(); ++i) {
    if (fractions[i].second == 0.0) {
      Warn(key, "rational " + std::to_string(i + 1) + " is " + FormatDouble(fractions[i].first) +
                    "/0 (zero denominator); ignored");
      return std::nullopt;
    }
    values.push_back(fractions[i].first / fractions[i].second);
  }
  return values;
}

std::optional<long> ExifTags::Integer(std::string_view key) const {
  const Exiv2::Exifdatum* datum = Find(key);
  if (datum == nullptr) return std::nullopt;
  const Exiv2::TypeId type = datum->typeId();
  if ((type != Exiv2::unsignedByte && type != Exiv2::unsignedShort && type != Exiv2::unsignedLong &&
       type != Exiv2::signedShort && type != Exiv2::signedLong) ||
      datum->count() != 1) {
    Warn(key, "is " + TypeAndCount(*datum) + ", expected one integer; ignored");
    return std::nullopt;
  }
  return datum->toLong(0);
}

}  // namespace boresight::exif_internal
