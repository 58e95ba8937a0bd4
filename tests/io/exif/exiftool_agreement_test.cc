// Compares ReadPhotoExif with Debian's exiftool (package libimage-exiftool-perl), run live on the
// test photos. Skipped, with the reason shown, when exiftool is not installed.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/exif/read_photo_exif.h"

namespace boresight {
namespace {

bool ExiftoolInstalled() { return std::system("command -v exiftool > /dev/null 2>&1") == 0; }

// exiftool's numeric (-n) JSON for the files, one object per file in the given order (one run,
// since exiftool takes about half a second to start).
nlohmann::json RunExiftool(const std::vector<std::string>& paths) {
  std::string command =
      "exiftool -n -j -Make -Model -FocalLength -DateTimeOriginal -SubSecTimeOriginal "
      "-GPSLatitude -GPSLongitude -GPSAltitude -GPSHPositioningError";
  for (const std::string& path : paths) command += " '" + path + "'";
  command += " 2>/dev/null";
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return nlohmann::json();
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    output.append(buffer.data(), n);
  pclose(pipe);
  const nlohmann::json parsed = nlohmann::json::parse(output, nullptr, false);
  return parsed.is_array() && parsed.size() == paths.size() ? parsed : nlohmann::json();
}

// exiftool prints "16" as a number and "00" as a string; both as text.
std::string AsText(const nlohmann::json& value) {
  return value.is_string() ? value.get<std::string>() : value.dump();
}

TEST(ExiftoolAgreement, IdentityTimeAndPositionAgreeOnEveryTestPhoto) {
  if (!ExiftoolInstalled()) {
    GTEST_SKIP() << "exiftool is not installed (apt-get install libimage-exiftool-perl)";
  }
  const std::string dir = std::string(BORESIGHT_TEST_DATA_DIR) + "/exif/";
  std::vector<std::string> paths;
  for (const char* name :
       {"exiftool/NikonD2Hs.jpg", "exiftool/Apple_iPhone7.jpg", "exiftool/GoPro_HERO6.jpg",
        "exiftool/FujiS1Pro_GPS.jpg", "exiftool/Nikon_E775.jpg", "exiftool/Nikon_D70.nef",
        "ianare/DSCN0010.jpg", "ianare/45-gps_ifd.jpg"}) {
    paths.push_back(dir + name);
  }
  const nlohmann::json all_expected = RunExiftool(paths);
  ASSERT_TRUE(all_expected.is_array()) << "exiftool gave no usable output";
  for (size_t i = 0; i < paths.size(); ++i) {
    SCOPED_TRACE(paths[i]);
    const nlohmann::json& expected = all_expected[i];
    ASSERT_EQ(expected.value("SourceFile", ""), paths[i]);
    const PhotoExif exif = ReadPhotoExif(paths[i]);
    EXPECT_EQ(exif.make, AsText(expected.at("Make")));
    EXPECT_EQ(exif.model, AsText(expected.at("Model")));
    EXPECT_EQ(exif.date_time_original_text.value_or(""),
              AsText(expected.value("DateTimeOriginal", nlohmann::json(""))));
    EXPECT_EQ(exif.sub_sec_time_original.value_or(""),
              AsText(expected.value("SubSecTimeOriginal", nlohmann::json(""))));
    const double focal_mm = expected.at("FocalLength").get<double>();
    if (focal_mm > 0.0) {
      EXPECT_DOUBLE_EQ(exif.focal_length_mm, focal_mm);
    } else {
      EXPECT_TRUE(std::isnan(exif.focal_length_mm));
    }
    EXPECT_EQ(exif.gps.lat_deg.has_value(), expected.contains("GPSLatitude"));
    if (exif.gps.lat_deg && expected.contains("GPSLatitude")) {
      EXPECT_NEAR(*exif.gps.lat_deg, expected["GPSLatitude"].get<double>(), 1e-12);
      EXPECT_NEAR(*exif.gps.lon_deg, expected["GPSLongitude"].get<double>(), 1e-12);
    }
    EXPECT_EQ(exif.gps.altitude_msl_m.has_value(), expected.contains("GPSAltitude"));
    if (exif.gps.altitude_msl_m && expected.contains("GPSAltitude")) {
      EXPECT_NEAR(*exif.gps.altitude_msl_m, expected["GPSAltitude"].get<double>(), 1e-8);
    }
    EXPECT_EQ(exif.gps.h_positioning_error_m.has_value(),
              expected.contains("GPSHPositioningError"));
  }
}

}  // namespace
}  // namespace boresight
