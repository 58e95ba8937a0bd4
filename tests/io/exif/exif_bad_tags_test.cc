// Unusable tags, made by editing a real photo's EXIF in memory with Exiv2: each is reported with
// the file and the tag, the value is left empty, and nothing throws.
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <exiv2/exiv2.hpp>

#include "io/exif/read_photo_exif.h"

namespace boresight {
namespace {

const char kSource[] = "IMG_7.JPG";

std::vector<std::uint8_t> IphoneJpeg() {
  std::ifstream in(std::string(BORESIGHT_TEST_DATA_DIR) + "/exif/exiftool/Apple_iPhone7.jpg",
                   std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void Erase(Exiv2::ExifData& data, const char* key) {
  const auto it = data.findKey(Exiv2::ExifKey(key));
  if (it != data.end()) data.erase(it);
}

// The iPhone sample with `edit` applied to its EXIF, read back by ReadPhotoExif.
PhotoExif ReadEdited(const std::function<void(Exiv2::ExifData&)>& edit) {
  const std::vector<std::uint8_t> original = IphoneJpeg();
  auto image = Exiv2::ImageFactory::open(original.data(), static_cast<long>(original.size()));
  image->readMetadata();
  edit(image->exifData());
  image->writeMetadata();
  Exiv2::BasicIo& io = image->io();
  io.seek(0, Exiv2::BasicIo::beg);
  const Exiv2::DataBuf buffer = io.read(static_cast<long>(io.size()));
  const std::vector<std::uint8_t> edited(buffer.pData_, buffer.pData_ + buffer.size_);
  return ReadPhotoExif(edited, kSource);
}

std::string AllWarnings(const PhotoExif& exif) {
  std::string text;
  for (const std::string& warning : exif.warnings) text += warning + "\n";
  return text;
}

// True when exactly one warning starts with "IMG_7.JPG: key: " and contains `reason_part`.
::testing::AssertionResult WarnsOnce(const PhotoExif& exif, const std::string& key,
                                     const std::string& reason_part) {
  const std::string prefix = std::string(kSource) + ": " + key + ": ";
  int matches = 0;
  for (const std::string& warning : exif.warnings) {
    if (warning.rfind(prefix, 0) == 0 && warning.find(reason_part) != std::string::npos) ++matches;
  }
  if (matches == 1) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << matches << " warnings \"" << prefix << "..." << reason_part << "...\" in:\n"
         << AllWarnings(exif);
}

TEST(ExifBadTags, UneditedCopyHasNoWarnings) {
  const PhotoExif exif = ReadEdited([](Exiv2::ExifData&) {});
  EXPECT_TRUE(exif.warnings.empty()) << AllWarnings(exif);
  EXPECT_TRUE(exif.gps.lat_deg.has_value());
  EXPECT_EQ(exif.t_cam_ns, 1475086685'813'000'000);
}

TEST(ExifBadTags, LatitudeWithTwoRationalsDropsThePosition) {
  const PhotoExif exif =
      ReadEdited([](Exiv2::ExifData& data) { data["Exif.GPSInfo.GPSLatitude"] = "53/1 22/1"; });
  EXPECT_TRUE(WarnsOnce(exif, "Exif.GPSInfo.GPSLatitude", "has 2 rational(s), expected 3"));
  EXPECT_FALSE(exif.gps.lat_deg.has_value());
  EXPECT_FALSE(exif.gps.lon_deg.has_value());
  EXPECT_TRUE(exif.gps.altitude_msl_m.has_value());  // the rest of the GPS IFD is still read
}

TEST(ExifBadTags, ZeroDenominatorIsReported) {
  const PhotoExif exif = ReadEdited(
      [](Exiv2::ExifData& data) { data["Exif.GPSInfo.GPSLongitude"] = "1/1 27/0 2404/100"; });
  EXPECT_TRUE(WarnsOnce(exif, "Exif.GPSInfo.GPSLongitude", "rational 2 is 27/0"));
  EXPECT_FALSE(exif.gps.lon_deg.has_value());
}

TEST(ExifBadTags, MinutesOfSixtyOrMoreAreRejected) {
  const PhotoExif exif =
      ReadEdited([](Exiv2::ExifData& data) { data["Exif.GPSInfo.GPSLatitude"] = "53/1 60/1 0/1"; });
  EXPECT_TRUE(WarnsOnce(exif, "Exif.GPSInfo.GPSLatitude", "is not an angle of 0..90 deg"));
  EXPECT_FALSE(exif.gps.lat_deg.has_value());
}

TEST(ExifBadTags, UnknownOrMissingHemisphereDropsThePosition) {
  PhotoExif exif =
      ReadEdited([](Exiv2::ExifData& data) { data["Exif.GPSInfo.GPSLatitudeRef"] = "X"; });
  EXPECT_TRUE(WarnsOnce(exif, "Exif.GPSInfo.GPSLatitudeRef", "'X' is neither N nor S"));
  EXPECT_FALSE(exif.gps.lat_deg.has_value());
  exif = ReadEdited([](Exiv2::ExifData& data) { Erase(data, "Exif.GPSInfo.GPSLongitudeRef"); });
  EXPECT_TRUE(WarnsOnce(exif, "Exif.GPSInfo.GPSLongitudeRef", "missing"));
  EXPECT_FALSE(exif.gps.lon_deg.has_value());
}

TEST(ExifBadTags, AltitudeReference) {
  PhotoExif exif =
      ReadEdited([](Exiv2::ExifData& data) { data["Exif.GPSInfo.GPSAltitudeRef"] = "1"; });
  EXPECT_TRUE(exif.warnings.empty()) << AllWarnings(exif);
  EXPECT_DOUBLE_EQ(*exif.gps.altitude_msl_m, -13822.0 / 191.0);
  exif = ReadEdited([](Exiv2::ExifData& data) { data["Exif.GPSInfo.GPSAltitudeRef"] = "2"; });
  EXPECT_TRUE(WarnsOnce(exif, "Exif.GPSInfo.GPSAltitudeRef", "2 is neither 0 (above)"));
  EXPECT_FALSE(exif.gps.altitude_msl_m.has_value());
  exif = ReadEdited([](Exiv2::ExifData& data) { Erase(data, "Exif.GPSInfo.GPSAltitudeRef"); });
  EXPECT_TRUE(WarnsOnce(exif, "Exif.GPSInfo.GPSAltitudeRef", "missing; taken as 0"));
  EXPECT_DOUBLE_EQ(*exif.gps.altitude_msl_m, 13822.0 / 191.0);
}

TEST(ExifBadTags, BadGpsTimeAndDate) {
  PhotoExif exif =
      ReadEdited([](Exiv2::ExifData& data) { data["Exif.GPSInfo.GPSTimeStamp"] = "25/1 0/1 0/1"; });
  EXPECT_TRUE(WarnsOnce(exif, "Exif.GPSInfo.GPSTimeStamp", "is not a time of day"));
  EXPECT_FALSE(exif.gps.time_of_day_utc_s.has_value());
  EXPECT_FALSE(exif.gps.t_utc_s.has_value());
  EXPECT_EQ(exif.gps.date_stamp, "2016:09:28");
  exif =
      ReadEdited([](Exiv2::ExifData& data) { data["Exif.GPSInfo.GPSDateStamp"] = "2016:02:30"; });
  EXPECT_TRUE(WarnsOnce(exif, "Exif.GPSInfo.GPSDateStamp", "'2016:02:30' is not a valid"));
  EXPECT_FALSE(exif.gps.t_utc_s.has_value());
  EXPECT_TRUE(exif.gps.time_of_day_utc_s.has_value());
}

TEST(ExifBadTags, DirectionWithoutReference) {
  const PhotoExif exif =
      ReadEdited([](Exiv2::ExifData& data) { Erase(data, "Exif.GPSInfo.GPSImgDirectionRef"); });
  EXPECT_TRUE(WarnsOnce(exif, "Exif.GPSInfo.GPSImgDirectionRef", "reference of GPSImgDirection"));
  EXPECT_TRUE(exif.gps.img_direction_rad.has_value());
  EXPECT_EQ(exif.gps.img_direction_ref, "");
}

TEST(ExifBadTags, BadSubSecondsKeepTheWholeSecond) {
  const PhotoExif exif =
      ReadEdited([](Exiv2::ExifData& data) { data["Exif.Photo.SubSecTimeOriginal"] = "8a3"; });
  EXPECT_TRUE(WarnsOnce(exif, "Exif.Photo.SubSecTimeOriginal", "'8a3' is not 1 to 9 digits"));
  EXPECT_EQ(exif.sub_sec_time_original, "8a3");
  EXPECT_EQ(exif.t_cam_ns, 1475086685'000'000'000);
}

TEST(ExifBadTags, OffsetTimeOriginalGivesUtcOrAWarning) {
  PhotoExif exif =
      ReadEdited([](Exiv2::ExifData& data) { data["Exif.Photo.OffsetTimeOriginal"] = "+01:00"; });
  EXPECT_TRUE(exif.warnings.empty()) << AllWarnings(exif);
  EXPECT_EQ(exif.offset_time_original, "+01:00");
  EXPECT_EQ(exif.utc_offset_s, 3600);
  EXPECT_DOUBLE_EQ(*exif.t_utc_from_offset_s, 1475086685.813 - 3600.0);
  EXPECT_EQ(exif.t_cam_ns, 1475086685'813'000'000);  // the camera clock itself stays unshifted
  exif =
      ReadEdited([](Exiv2::ExifData& data) { data["Exif.Photo.OffsetTimeOriginal"] = "+25:00"; });
  EXPECT_TRUE(WarnsOnce(exif, "Exif.Photo.OffsetTimeOriginal", "'+25:00' is not an offset"));
  EXPECT_FALSE(exif.utc_offset_s.has_value());
  EXPECT_FALSE(exif.t_utc_from_offset_s.has_value());
}

TEST(ExifBadTags, BadOrMissingDateTimeOriginal) {
  PhotoExif exif = ReadEdited(
      [](Exiv2::ExifData& data) { data["Exif.Photo.DateTimeOriginal"] = "2016:13:28 18:18:05"; });
  EXPECT_TRUE(WarnsOnce(exif, "Exif.Photo.DateTimeOriginal", "month 13 is not 1..12"));
  EXPECT_EQ(exif.date_time_original_text, "2016:13:28 18:18:05");
  EXPECT_FALSE(exif.date_time_original.has_value());
  EXPECT_FALSE(exif.t_cam.has_value());
  EXPECT_FALSE(exif.t_cam_s.has_value());
  exif = ReadEdited([](Exiv2::ExifData& data) { Erase(data, "Exif.Photo.DateTimeOriginal"); });
  EXPECT_TRUE(WarnsOnce(exif, "Exif.Photo.DateTimeOriginal", "missing: the capture time"));
  EXPECT_FALSE(exif.t_cam_ns.has_value());
}

TEST(ExifBadTags, DatesBeyondTheNanosecondCountAreReported) {
  // 2300 is a valid calendar year, but int64 nanoseconds since 1970 end in 2262.
  PhotoExif exif = ReadEdited([](Exiv2::ExifData& data) {
    data["Exif.Photo.DateTimeOriginal"] = "2300:09:28 18:18:05";
    data["Exif.Photo.OffsetTimeOriginal"] = "+01:00";
  });
  EXPECT_TRUE(WarnsOnce(exif, "Exif.Photo.DateTimeOriginal",
                        "'2300:09:28 18:18:05' is outside the years of t_cam_ns"));
  ASSERT_TRUE(exif.date_time_original.has_value());
  EXPECT_EQ(exif.date_time_original->year, 2300);
  EXPECT_FALSE(exif.t_cam.has_value());
  EXPECT_FALSE(exif.t_cam_ns.has_value());
  EXPECT_FALSE(exif.t_cam_s.has_value());
  EXPECT_EQ(exif.utc_offset_s, 3600);
  EXPECT_FALSE(exif.t_utc_from_offset_s.has_value());
  exif =
      ReadEdited([](Exiv2::ExifData& data) { data["Exif.GPSInfo.GPSDateStamp"] = "2300:09:28"; });
  EXPECT_TRUE(WarnsOnce(exif, "Exif.GPSInfo.GPSDateStamp",
                        "'2300:09:28' is outside the years of t_utc_ns"));
  EXPECT_FALSE(exif.gps.t_utc_ns.has_value());
  EXPECT_FALSE(exif.gps.t_utc_s.has_value());
  EXPECT_EQ(exif.gps.date_stamp, "2300:09:28");
}

TEST(ExifBadTags, FocalLengthOfTheWrongTypeAndMissingIdentity) {
  const PhotoExif exif = ReadEdited([](Exiv2::ExifData& data) {
    Erase(data, "Exif.Photo.FocalLength");
    const Exiv2::AsciiValue text("fifty");
    data.add(Exiv2::ExifKey("Exif.Photo.FocalLength"), &text);
    Erase(data, "Exif.Image.Model");
  });
  EXPECT_TRUE(WarnsOnce(exif, "Exif.Photo.FocalLength", "expected 1 rational(s)"));
  EXPECT_TRUE(std::isnan(exif.focal_length_mm));
  EXPECT_TRUE(WarnsOnce(exif, "Exif.Image.Model", "missing"));
  EXPECT_EQ(exif.model, "");
  EXPECT_EQ(exif.make, "Apple");
}

TEST(ExifBadTags, ImageWithoutExifIsReadWithAWarning) {
  const PhotoExif exif = ReadEdited([](Exiv2::ExifData& data) { data.clear(); });
  EXPECT_EQ(exif.file_name, kSource);
  EXPECT_FALSE(exif.t_cam.has_value());
  ASSERT_EQ(exif.warnings.size(), 1u) << AllWarnings(exif);
  EXPECT_EQ(exif.warnings[0], "IMG_7.JPG: no EXIF data: camera and capture time unknown");
}

}  // namespace
}  // namespace boresight
