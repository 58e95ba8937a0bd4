#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "calib/estimate/control_point.h"
#include "expect_input_error.h"
#include "io/control_points_io.h"

namespace boresight {
namespace {

const char kSource[] = "observations.csv";

std::vector<ImageObservation> ReadText(const std::string& text,
                                       std::vector<std::string>* warnings = nullptr) {
  std::istringstream in(text);
  return ReadObservationsCsv(in, kSource, warnings);
}

::testing::AssertionResult ReadFails(const std::string& text, int line, const std::string& key,
                                     const std::string& reason_part) {
  return ThrowsInputError([&] { ReadText(text); }, kSource, line, key, reason_part);
}

TEST(ReadObservationsCsv, ReadsObservationsWithLinesAndOptionalSigma) {
  const std::vector<ImageObservation> observations = ReadText(
      "image,point_id,u_px,v_px,sigma_px\n"
      "IMG_0001.JPG,P1,1024.25,-0.5,0.3\n"
      "\n"
      "IMG_0001.JPG,P2,0,767.75,\n");
  ASSERT_EQ(observations.size(), 2u);
  EXPECT_EQ(observations[0].image_name, "IMG_0001.JPG");
  EXPECT_EQ(observations[0].point_id, "P1");
  EXPECT_EQ(observations[0].pixel_px, Eigen::Vector2d(1024.25, -0.5));
  EXPECT_TRUE(observations[0].has_sigma);
  EXPECT_EQ(observations[0].sigma_px, 0.3);
  EXPECT_EQ(observations[0].source_line, 2);
  EXPECT_EQ(observations[1].pixel_px, Eigen::Vector2d(0.0, 767.75));
  EXPECT_FALSE(observations[1].has_sigma);
  EXPECT_EQ(observations[1].sigma_px, 0.0);
  EXPECT_EQ(observations[1].source_line, 4);
}

TEST(ReadObservationsCsv, ColumnOrderIsFreeAndSigmaColumnOptional) {
  const std::vector<ImageObservation> observations = ReadText(
      "v_px,u_px,point_id,image\n"
      "20,10,\"door, left\",a.jpg\n");
  ASSERT_EQ(observations.size(), 1u);
  EXPECT_EQ(observations[0].pixel_px, Eigen::Vector2d(10.0, 20.0));
  EXPECT_EQ(observations[0].point_id, "door, left");
  EXPECT_FALSE(observations[0].has_sigma);
}

TEST(ReadObservationsCsv, ExtraColumnsWarn) {
  std::vector<std::string> warnings;
  ReadText("image,point_id,u_px,v_px,detector\na.jpg,P1,1,2,apriltag\n", &warnings);
  EXPECT_EQ(warnings, std::vector<std::string>{
                          "observations.csv:1: column detector: unknown column, ignored"});
}

TEST(ReadObservationsCsv, MessageOfTheFormatsPage) {
  std::string text = "image,point_id,u_px,v_px\n";
  for (int line = 2; line < 17; ++line) text += "a.jpg,P" + std::to_string(line) + ",1,2\n";
  text += "a.jpg,P17,abc,2\n";
  try {
    ReadText(text);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "observations.csv:17: column u_px: 'abc' is not a number");
  }
}

TEST(ReadObservationsCsv, ErrorsNameLineAndColumn) {
  const std::string header = "image,point_id,u_px,v_px,sigma_px\n";
  EXPECT_TRUE(
      ReadFails("image,point_id,u_px\na.jpg,P1,2\n", 1, "column v_px", "missing required column"));
  EXPECT_TRUE(ReadFails(header + "a.jpg,P1,1,inf,\n", 2, "column v_px", "not a finite number"));
  EXPECT_TRUE(ReadFails(header + "a.jpg,P1,NaN,1,\n", 2, "column u_px", "not a finite number"));
  EXPECT_TRUE(ReadFails(header + "a.jpg,P1,1,2,-1\n", 2, "column sigma_px", "must be positive"));
  EXPECT_TRUE(ReadFails(header + "a.jpg,P1,1,2,0\n", 2, "column sigma_px", "must be positive"));
  EXPECT_TRUE(ReadFails(header + "a.jpg,P1,1,2,x\n", 2, "column sigma_px", "'x' is not a number"));
  EXPECT_TRUE(ReadFails(header + ",P1,1,2,\n", 2, "column image", "empty"));
  EXPECT_TRUE(ReadFails(header + "a.jpg,,1,2,\n", 2, "column point_id", "empty"));
  EXPECT_TRUE(ReadFails(header + "photos/a.jpg,P1,1,2,\n", 2, "column image",
                        "'photos/a.jpg' contains a folder: give the image file name only"));
  EXPECT_TRUE(
      ReadFails(header + "C:\\photos\\a.jpg,P1,1,2,\n", 2, "column image", "contains a folder"));
}

TEST(ReadObservationsCsv, SamePointTwiceInOneImageNamesBothLines) {
  EXPECT_TRUE(ReadFails(
      "image,point_id,u_px,v_px\n"
      "a.jpg,P1,1,2\n"
      "b.jpg,P1,1,2\n"
      "a.jpg,P2,1,2\n"
      "a.jpg,P1,5,6\n",
      5, "column point_id", "point 'P1' is observed twice in image 'a.jpg' (first on line 2)"));
}

TEST(ReadObservationsCsv, EmptyOrHeaderOnlyFilesAreErrors) {
  EXPECT_TRUE(ReadFails("", 0, "", "file is empty: expected the header image,point_id,u_px,v_px"));
  EXPECT_TRUE(ReadFails("image,point_id,u_px,v_px\n", 1, "",
                        "no observations (the file has a header only)"));
}

TEST(ReadObservationsCsv, ReadsTheFixtureFile) {
  const std::string path = std::string(BORESIGHT_TEST_DATA_DIR) + "/io/observations.csv";
  std::vector<std::string> warnings;
  const std::vector<ImageObservation> observations = ReadObservationsCsv(path, &warnings);
  ASSERT_EQ(observations.size(), 5u);
  EXPECT_EQ(observations[2].image_name, "IMG_0002.JPG");
  EXPECT_EQ(observations[2].point_id, "door, left");
  EXPECT_EQ(observations[2].pixel_px, Eigen::Vector2d(233.5, 3120.25));
  EXPECT_EQ(observations[2].source_line, 5);
  EXPECT_FALSE(observations[4].has_sigma);
  EXPECT_TRUE(warnings.empty());
}

TEST(WriteObservationsCsv, RoundTripsExactly) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> pixel(-0.5, 6000.0);
  std::uniform_real_distribution<double> sigma(0.05, 3.0);
  std::vector<ImageObservation> observations;
  for (int i = 0; i < 50; ++i) {
    ImageObservation observation;
    observation.image_name = (i % 2 ? "IMG, " : "DSC_") + std::to_string(i / 5) + ".JPG";
    observation.point_id = (i % 3 ? "\"q\"" : "#") + std::to_string(i);
    observation.pixel_px = Eigen::Vector2d(pixel(random), pixel(random) / 7.0);
    observation.has_sigma = i % 4 != 0;
    if (observation.has_sigma) observation.sigma_px = sigma(random);
    observations.push_back(observation);
  }
  std::ostringstream out;
  WriteObservationsCsv(out, observations);
  const std::vector<ImageObservation> read = ReadText(out.str());
  ASSERT_EQ(read.size(), observations.size());
  for (size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(read[i].image_name, observations[i].image_name);
    EXPECT_EQ(read[i].point_id, observations[i].point_id);
    EXPECT_EQ(read[i].pixel_px, observations[i].pixel_px);
    EXPECT_EQ(read[i].sigma_px, observations[i].sigma_px);
    EXPECT_EQ(read[i].has_sigma, observations[i].has_sigma);
    EXPECT_EQ(read[i].source_line, static_cast<int>(i) + 3);  // a comment line, then the header
  }
}

TEST(WriteObservationsCsv, RejectsValuesThatWouldNotReadBack) {
  ImageObservation observation;
  observation.image_name = "a.jpg";
  observation.point_id = "P1";
  std::ostringstream out;
  EXPECT_NO_THROW(WriteObservationsCsv(out, {observation}));
  observation.image_name = "dir/a.jpg";
  EXPECT_THROW(WriteObservationsCsv(out, {observation}), std::invalid_argument);
  observation.image_name = "a.jpg";
  observation.pixel_px.x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(WriteObservationsCsv(out, {observation}), std::invalid_argument);
  observation.pixel_px.x() = 1.0;
  observation.has_sigma = true;
  observation.sigma_px = -1.0;
  EXPECT_THROW(WriteObservationsCsv(out, {observation}), std::invalid_argument);
}

}  // namespace
}  // namespace boresight
