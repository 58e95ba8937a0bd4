// Expected values come from Debian's exiftool 12.57, run on the same files:
//   exiftool -n -j -Make -Model -SerialNumber -LensModel -Lens -FocalLength -DateTimeOriginal
//     -SubSecTimeOriginal -OffsetTimeOriginal -GPSLatitude -GPSLongitude -GPSAltitude
//     -GPSAltitudeRef -GPSTimeStamp -GPSDateStamp -GPSImgDirection -GPSImgDirectionRef
//     -GPSHPositioningError -GPSMapDatum FILE
// and the raw rationals from `exiftool -v3 FILE`. Seconds since 1970 from Python's calendar.timegm.
#include "io/exif/read_photo_exif.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../expect_input_error.h"

namespace boresight {
namespace {

const std::string kExifDir = std::string(BORESIGHT_TEST_DATA_DIR) + "/exif/";

std::string DataPath(const std::string& name) { return kExifDir + name; }

// True when some warning contains every one of the parts.
bool HasWarning(const PhotoExif& exif, const std::vector<std::string>& parts) {
  return std::any_of(exif.warnings.begin(), exif.warnings.end(), [&](const std::string& warning) {
    return std::all_of(parts.begin(), parts.end(), [&](const std::string& part) {
      return warning.find(part) != std::string::npos;
    });
  });
}

std::string AllWarnings(const PhotoExif& exif) {
  std::string text;
  for (const std::string& warning : exif.warnings) text += warning + "\n";
  return text;
}

TEST(ReadPhotoExif, NikonD2HsIdentityAndSubSecondTime) {
  const PhotoExif exif = ReadPhotoExif(DataPath("exiftool/NikonD2Hs.jpg"));
  EXPECT_EQ(exif.file_name, "NikonD2Hs.jpg");
  EXPECT_EQ(exif.make, "NIKON CORPORATION");
  EXPECT_EQ(exif.model, "NIKON D2Hs");
  EXPECT_EQ(exif.serial_number, "3001006");  // Nikon maker note SerialNumber
  // exiftool's Lens is "50mm f/1.8" ("50 50 1.8 1.8" with -n); this is Exiv2's rendering.
  EXPECT_EQ(exif.lens, "50mm F1.8");
  EXPECT_DOUBLE_EQ(exif.focal_length_mm, 50.0);
  ASSERT_TRUE(exif.date_time_original_text.has_value());
  EXPECT_EQ(*exif.date_time_original_text, "2005:03:18 02:55:18");
  EXPECT_EQ(exif.date_time_original, (CivilDateTime{2005, 3, 18, 2, 55, 18}));
  EXPECT_EQ(exif.sub_sec_time_original, "16");
  EXPECT_FALSE(exif.offset_time_original.has_value());
  EXPECT_FALSE(exif.utc_offset_s.has_value());
  EXPECT_FALSE(exif.t_utc_from_offset_s.has_value());
  ASSERT_TRUE(exif.t_cam.has_value());
  EXPECT_EQ(exif.t_cam->fraction_ns, 160'000'000);
  EXPECT_EQ(exif.t_cam_ns, 1111114518'160'000'000);
  EXPECT_DOUBLE_EQ(*exif.t_cam_s, 1111114518.16);
  // A GPS IFD with GPSVersionID only: no fix.
  EXPECT_TRUE(exif.gps.has_gps_ifd);
  EXPECT_FALSE(exif.gps.lat_deg.has_value());
  EXPECT_FALSE(exif.gps.t_utc_s.has_value());
  EXPECT_TRUE(exif.warnings.empty()) << AllWarnings(exif);
}

TEST(ReadPhotoExif, IphoneGpsDirectionAndPositioningError) {
  const PhotoExif exif = ReadPhotoExif(DataPath("exiftool/Apple_iPhone7.jpg"));
  EXPECT_EQ(exif.make, "Apple");
  EXPECT_EQ(exif.model, "iPhone 7");
  EXPECT_EQ(exif.lens, "iPhone 7 back camera 3.99mm f/1.8");
  EXPECT_EQ(exif.serial_number, "");
  EXPECT_DOUBLE_EQ(exif.focal_length_mm, 3.99);
  EXPECT_EQ(exif.t_cam_ns, 1475086685'813'000'000);
  const ExifGps& gps = exif.gps;
  // 53/1 22/1 5825/100 N, 1/1 27/1 2404/100 W.
  ASSERT_TRUE(gps.lat_deg && gps.lon_deg);
  EXPECT_NEAR(*gps.lat_deg, 53.3828472222222, 1e-12);
  EXPECT_NEAR(*gps.lon_deg, -1.45667777777778, 1e-12);
  EXPECT_DOUBLE_EQ(*gps.altitude_msl_m, 13822.0 / 191.0);  // 72.36649215 m, ref 0
  EXPECT_DOUBLE_EQ(*gps.time_of_day_utc_s, 17 * 3600 + 17 * 60 + 58.65);
  EXPECT_EQ(gps.date_stamp, "2016:09:28");
  EXPECT_EQ(gps.t_utc_ns, 1475083078'650'000'000);
  EXPECT_NEAR(*gps.t_utc_s, 1475083078.65, 1e-6);
  EXPECT_EQ(gps.img_direction_ref, "T");
  EXPECT_NEAR(*gps.img_direction_rad, 137162.0 / 401.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(*gps.h_positioning_error_m, 165.0);
  // The camera runs on British summer time: one hour ahead of the GPS time, within a zone.
  EXPECT_NEAR(*exif.t_cam_s - *gps.t_utc_s, 3600 + 7.163, 1e-6);
  EXPECT_TRUE(exif.warnings.empty()) << AllWarnings(exif);
}

TEST(ReadPhotoExif, GoProAltitudeBelowSeaLevelAndBodySerial) {
  const PhotoExif exif = ReadPhotoExif(DataPath("exiftool/GoPro_HERO6.jpg"));
  EXPECT_EQ(exif.make, "GoPro");
  EXPECT_EQ(exif.model, "HERO6 Black");
  EXPECT_EQ(exif.serial_number, "C3221324657219");  // Exif.Photo.BodySerialNumber
  EXPECT_DOUBLE_EQ(exif.focal_length_mm, 3.0);
  EXPECT_EQ(exif.t_cam_ns, 1507028309'000'000'000);
  EXPECT_FALSE(exif.sub_sec_time_original.has_value());
  ASSERT_TRUE(exif.gps.lat_deg && exif.gps.lon_deg && exif.gps.altitude_msl_m);
  EXPECT_NEAR(*exif.gps.lat_deg, 40.6584191999722, 1e-12);
  EXPECT_NEAR(*exif.gps.lon_deg, -73.9933542999722, 1e-12);
  EXPECT_DOUBLE_EQ(*exif.gps.altitude_msl_m, -3.983);  // GPSAltitudeRef 1: below sea level
  EXPECT_EQ(exif.gps.t_utc_ns, 1507042694'000'000'000);
  EXPECT_FALSE(exif.gps.img_direction_rad.has_value());
  EXPECT_TRUE(exif.warnings.empty()) << AllWarnings(exif);
}

TEST(ReadPhotoExif, FujiDecimalMinutesTimeWithoutDateAndZeroFocalLength) {
  const PhotoExif exif = ReadPhotoExif(DataPath("exiftool/FujiS1Pro_GPS.jpg"));
  EXPECT_EQ(exif.make, "FUJIFILM");
  EXPECT_EQ(exif.model, "FinePixS1Pro");
  // 54/1 5938/100 0/1 N and 1/1 5485/100 0/1 W: minutes with decimals.
  EXPECT_NEAR(*exif.gps.lat_deg, 54.9896666666667, 1e-12);
  EXPECT_NEAR(*exif.gps.lon_deg, -1.91416666666667, 1e-12);
  EXPECT_FALSE(exif.gps.altitude_msl_m.has_value());
  EXPECT_DOUBLE_EQ(*exif.gps.time_of_day_utc_s, 14 * 3600 + 58 * 60 + 24);
  EXPECT_FALSE(exif.gps.date_stamp.has_value());
  EXPECT_FALSE(exif.gps.t_utc_s.has_value());  // no GPSDateStamp
  EXPECT_EQ(exif.gps.map_datum, "WGS84");
  EXPECT_EQ(exif.t_cam_ns, 1026575908'000'000'000);
  // FocalLength is 0/16777216: unknown, reported.
  EXPECT_TRUE(std::isnan(exif.focal_length_mm));
  EXPECT_TRUE(HasWarning(exif, {"FujiS1Pro_GPS.jpg: Exif.Photo.FocalLength: is 0"}))
      << AllWarnings(exif);
  EXPECT_EQ(exif.warnings.size(), 1u) << AllWarnings(exif);
}

TEST(ReadPhotoExif, NikonE775WithoutSubSecondsOrGps) {
  const PhotoExif exif = ReadPhotoExif(DataPath("exiftool/Nikon_E775.jpg"));
  EXPECT_EQ(exif.make, "NIKON");
  EXPECT_EQ(exif.model, "E775");
  EXPECT_DOUBLE_EQ(exif.focal_length_mm, 8.6);
  EXPECT_EQ(exif.t_cam_ns, 996670643'000'000'000);
  EXPECT_EQ(exif.t_cam->fraction_ns, 0);
  EXPECT_FALSE(exif.gps.has_gps_ifd);
  EXPECT_TRUE(exif.warnings.empty()) << AllWarnings(exif);
}

TEST(ReadPhotoExif, NikonRawNef) {
  const PhotoExif exif = ReadPhotoExif(DataPath("exiftool/Nikon_D70.nef"));
  EXPECT_EQ(exif.make, "NIKON CORPORATION");
  EXPECT_EQ(exif.model, "NIKON D70");
  EXPECT_EQ(exif.serial_number, "12345678");  // Nikon maker note SerialNO
  EXPECT_EQ(exif.lens, "18-70mm F3.5-4.5");   // exiftool -n: "18 70 3.5 4.5"
  EXPECT_DOUBLE_EQ(exif.focal_length_mm, 18.0);
  EXPECT_EQ(exif.sub_sec_time_original, "00");
  EXPECT_EQ(exif.t_cam_ns, 1086796955'000'000'000);
}

TEST(ReadPhotoExif, CoolpixGpsDateThatDisagreesWithTheCameraClockIsReported) {
  const PhotoExif exif = ReadPhotoExif(DataPath("ianare/DSCN0010.jpg"));
  EXPECT_EQ(exif.make, "NIKON");
  EXPECT_EQ(exif.model, "COOLPIX P6000");
  EXPECT_DOUBLE_EQ(exif.focal_length_mm, 24.0);
  EXPECT_EQ(exif.t_cam_ns, 1224692919'000'000'000);  // 2008-10-22 16:28:39
  // 43/1 28/1 281400000/100000000 N, 11/1 53/1 645599999/100000000 E.
  EXPECT_NEAR(*exif.gps.lat_deg, 43.4674483333333, 1e-12);
  EXPECT_NEAR(*exif.gps.lon_deg, 11.8851266666639, 1e-12);
  EXPECT_FALSE(exif.gps.altitude_msl_m.has_value());     // GPSAltitudeRef without GPSAltitude
  EXPECT_EQ(exif.gps.t_utc_ns, 1224772027'240'000'000);  // 2008-10-23 14:27:07.24
  EXPECT_EQ(exif.gps.map_datum, "WGS-84");
  EXPECT_EQ(exif.gps.img_direction_ref, "");
  EXPECT_FALSE(exif.gps.img_direction_rad.has_value());
  // The GPS date is one day ahead: camera minus GPS is -21.97 h, which no zone explains.
  EXPECT_TRUE(HasWarning(exif, {"DSCN0010.jpg: Exif.GPSInfo.GPSDateStamp: ", "-21.97 h"}))
      << AllWarnings(exif);
  EXPECT_EQ(exif.warnings.size(), 1u) << AllWarnings(exif);
}

TEST(ReadPhotoExif, CorruptGpsIfdIsReportedAndTheRestIsRead) {
  const PhotoExif exif = ReadPhotoExif(DataPath("ianare/45-gps_ifd.jpg"));
  EXPECT_EQ(exif.make, "Polyphony Digital Inc.");
  EXPECT_EQ(exif.model, "Gran Turismo 5");
  EXPECT_DOUBLE_EQ(exif.focal_length_mm, 59.5);
  EXPECT_EQ(exif.date_time_original_text, "2012:06:23 06:55:49");
  EXPECT_FALSE(exif.gps.has_gps_ifd);
  EXPECT_FALSE(exif.gps.lat_deg.has_value());
  EXPECT_TRUE(HasWarning(exif, {"45-gps_ifd.jpg: Exiv2 warning: ", "0x8825"})) << AllWarnings(exif);
  EXPECT_TRUE(HasWarning(exif, {"45-gps_ifd.jpg: Exif.Image.GPSTag: ", "could not be read"}))
      << AllWarnings(exif);
}

TEST(ReadPhotoExif, MemoryBufferGivesTheSameResultAsTheFile) {
  std::ifstream in(DataPath("exiftool/Apple_iPhone7.jpg"), std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  const PhotoExif from_memory = ReadPhotoExif(bytes, "photos/IMG_0001.JPG");
  const PhotoExif from_file = ReadPhotoExif(DataPath("exiftool/Apple_iPhone7.jpg"));
  EXPECT_EQ(from_memory.file_name, "IMG_0001.JPG");
  EXPECT_EQ(from_memory.model, from_file.model);
  EXPECT_EQ(from_memory.t_cam_ns, from_file.t_cam_ns);
  EXPECT_EQ(from_memory.gps.lat_deg, from_file.gps.lat_deg);
  EXPECT_EQ(from_memory.gps.t_utc_ns, from_file.gps.t_utc_ns);
}

TEST(ReadPhotoExif, UnreadableInputThrowsInputError) {
  EXPECT_TRUE(ThrowsInputError([] { ReadPhotoExif(DataPath("exiftool/missing.jpg")); },
                               DataPath("exiftool/missing.jpg"), 0, "", "no such file"));
  const std::vector<std::uint8_t> text = {'h', 'e', 'l', 'l', 'o', '\n'};
  EXPECT_TRUE(ThrowsInputError([&] { ReadPhotoExif(text, "notes.jpg"); }, "notes.jpg", 0, "",
                               "not an image whose metadata Exiv2 can read"));
  EXPECT_TRUE(ThrowsInputError([] { ReadPhotoExif(std::vector<std::uint8_t>{}, "empty.jpg"); },
                               "empty.jpg", 0, "", "empty"));
}

}  // namespace
}  // namespace boresight
