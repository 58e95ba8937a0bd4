#include "io/sensor_csv/images_csv.h"

#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../expect_input_error.h"
#include "io/exif/read_photo_exif.h"

namespace boresight {
namespace {

std::vector<ImageCameraTime> Read(const std::string& text,
                                  std::vector<std::string>* warnings = nullptr) {
  std::istringstream in(text);
  return ReadImagesCsv(in, "images.csv", warnings);
}

TEST(ImagesCsv, ReadsTheCameraClockTimes) {
  std::vector<std::string> warnings;
  const std::vector<ImageCameraTime> images = Read(
      "image,t_cam,remark\n"
      "IMG_0002.JPG,2024-05-02T10:31:12.270000,late\n"
      "IMG_0001.JPG,2024-05-02T10:31:12.25,\n"
      "IMG_0003.JPG,2024-05-02T10:31:13,\n",
      &warnings);
  ASSERT_EQ(images.size(), 3u);
  EXPECT_EQ(images[0].image, "IMG_0002.JPG");  // file order is kept
  EXPECT_EQ(images[0].source_line, 2);
  EXPECT_EQ(images[0].t_cam, (CameraTime{{2024, 5, 2, 10, 31, 12}, 270'000'000}));
  EXPECT_EQ(images[1].t_cam.fraction_ns, 250'000'000);
  EXPECT_EQ(images[2].t_cam.fraction_ns, 0);
  // 2024-05-02T10:31:12 is 1714645872 s after 1970-01-01 (Python calendar.timegm).
  EXPECT_EQ(images[0].t_cam.t_cam_ns(), 1714645872'270'000'000);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "images.csv:1: column remark: unknown column, ignored");
}

TEST(ImagesCsv, BadRowsThrow) {
  EXPECT_TRUE(ThrowsInputError([] { Read("image,t_cam\nA.JPG,2024-05-02 10:31:12\n"); },
                               "images.csv", 2, "column t_cam",
                               "'2024-05-02 10:31:12' is not YYYY-MM-DDTHH:MM:SS"));
  EXPECT_TRUE(ThrowsInputError([] { Read("image,t_cam\nA.JPG,2024-02-30T10:31:12\n"); },
                               "images.csv", 2, "column t_cam", "day 30 is not a day of month 2"));
  EXPECT_TRUE(ThrowsInputError(
      [] { Read("image,t_cam\nA.JPG,2024-05-02T10:31:12\nA.JPG,2024-05-02T10:31:13\n"); },
      "images.csv", 3, "column image", "duplicate image 'A.JPG' (first on line 2)"));
  EXPECT_TRUE(ThrowsInputError([] { Read("image,t_cam\nDCIM/A.JPG,2024-05-02T10:31:12\n"); },
                               "images.csv", 2, "column image", "has a folder"));
  EXPECT_TRUE(ThrowsInputError([] { Read("image,t_cam\n,2024-05-02T10:31:12\n"); }, "images.csv", 2,
                               "column image", "empty, a value is required"));
  EXPECT_TRUE(ThrowsInputError([] { Read("image\nA.JPG\n"); }, "images.csv", 1, "column t_cam",
                               "missing required column"));
}

TEST(ImagesCsv, WriteThenReadGivesTheSameTimes) {
  std::mt19937_64 random(5);
  std::uniform_int_distribution<std::int64_t> micros(946'684'800'000'000, 4'102'444'800'000'000);
  std::vector<ImageCameraTime> images(100);
  for (size_t i = 0; i < images.size(); ++i) {
    images[i].image = "IMG_" + std::to_string(i) + ".JPG";
    images[i].t_cam = CameraTime::FromTCamNs(micros(random) * 1000);
  }
  images[7].image = "name, with comma.jpg";
  std::stringstream text;
  WriteImagesCsv(text, images);
  const std::vector<ImageCameraTime> back = ReadImagesCsv(text, "images.csv");
  ASSERT_EQ(back.size(), images.size());
  for (size_t i = 0; i < images.size(); ++i) {
    EXPECT_EQ(back[i].image, images[i].image);
    EXPECT_EQ(back[i].t_cam, images[i].t_cam);
  }
  images[2].image = "a/b.jpg";
  std::ostringstream bad;
  EXPECT_THROW(WriteImagesCsv(bad, images), std::invalid_argument);
}

TEST(ImagesCsv, HoldsTheSameRepresentationAsTheExifReader) {
  const PhotoExif exif =
      ReadPhotoExif(std::string(BORESIGHT_TEST_DATA_DIR) + "/exif/exiftool/Apple_iPhone7.jpg");
  const std::optional<ImageCameraTime> row = ImageCameraTimeFromExif(exif);
  ASSERT_TRUE(row.has_value());
  std::stringstream text;
  WriteImagesCsv(text, std::vector<ImageCameraTime>{*row});
  EXPECT_NE(text.str().find("Apple_iPhone7.jpg,2016-09-28T18:18:05.813000\n"), std::string::npos)
      << text.str();
  const std::vector<ImageCameraTime> back = ReadImagesCsv(text, "images.csv");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].t_cam, *exif.t_cam);
  EXPECT_EQ(back[0].t_cam.t_cam_ns(), *exif.t_cam_ns);
  EXPECT_EQ(back[0].t_cam.t_cam_s(), *exif.t_cam_s);
  PhotoExif without_time;
  without_time.file_name = "x.jpg";
  EXPECT_FALSE(ImageCameraTimeFromExif(without_time).has_value());
}

TEST(ImagesCsv, ReadsTheExampleFile) {
  const std::vector<ImageCameraTime> images =
      ReadImagesCsv(std::string(BORESIGHT_TEST_DATA_DIR) + "/sensor_csv/example/images.csv");
  ASSERT_EQ(images.size(), 2u);
  EXPECT_EQ(images[1].t_cam.t_cam_ns() - images[0].t_cam.t_cam_ns(), 20'000'000);
}

}  // namespace
}  // namespace boresight
