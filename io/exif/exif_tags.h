// ExifTags: typed, checked access to the EXIF tags Exiv2 decoded from one file, for the EXIF
// readers of this folder. Every tag that is present but unusable (wrong type or count, a zero
// denominator, empty text) is reported as a warning "source: Exif.Group.Tag: reason" and read as
// absent. Values carry no unit here; the callers name them.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <exiv2/exiv2.hpp>

namespace boresight::exif_internal {

class ExifTags {
 public:
  // `data` and `warnings` must outlive this object. `source` names the file in warnings.
  ExifTags(const Exiv2::ExifData& data, std::string source, std::vector<std::string>* warnings);

  // The datum with this key ("Exif.Photo.DateTimeOriginal"), or nullptr. Never adds a datum.
  [[nodiscard]] const Exiv2::Exifdatum* Find(std::string_view key) const;
  // True when any datum's key starts with `prefix` ("Exif.GPSInfo.").
  [[nodiscard]] bool HasKeyWithPrefix(std::string_view prefix) const;
  // Appends "source: key: reason" to the warnings.
  void Warn(std::string_view key, const std::string& reason) const;

  // The text of an Ascii tag with trailing NULs and surrounding blanks removed (may be empty);
  // nullopt when the tag is absent or not Ascii (warned).
  [[nodiscard]] std::optional<std::string> Text(std::string_view key) const;
  // Exactly `count` (unsigned or signed) rationals as doubles; nullopt when absent, or when the
  // type or count is wrong or a denominator is 0 (warned).
  [[nodiscard]] std::optional<std::vector<double>> Rationals(std::string_view key,
                                                             size_t count) const;
  // One integer of a Byte, Short or Long tag; nullopt when absent or unusable (warned).
  [[nodiscard]] std::optional<long> Integer(std::string_view key) const;

  [[nodiscard]] const std::string& source() const { return source_; }

 private:
  const Exiv2::ExifData& data_;
  std::string source_;
  std::vector<std::string>* warnings_;
};

}  // namespace boresight::exif_internal
