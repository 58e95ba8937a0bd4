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

const char kSource[] = "control_points.csv";

std::vector<ControlPoint> ReadText(const std::string& text,
                                   std::vector<std::string>* warnings = nullptr) {
  std::istringstream in(text);
  return ReadControlPointsCsv(in, kSource, warnings);
}

// Success when reading `text` throws at `line` and `key` with a reason containing `reason_part`.
::testing::AssertionResult ReadFails(const std::string& text, int line, const std::string& key,
                                     const std::string& reason_part) {
  return ThrowsInputError([&] { ReadText(text); }, kSource, line, key, reason_part);
}

TEST(ReadControlPointsCsv, ReadsPointsWithoutSigma) {
  const std::vector<ControlPoint> points = ReadText(
      "# survey of 2024-05-02\n"
      "id,x_m,y_m,z_m\n"
      "P1,10.5,-2.25,3\n"
      "P2, 1e3 ,0,-0.125\n");
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].id, "P1");
  EXPECT_EQ(points[0].point_in_world_m, Eigen::Vector3d(10.5, -2.25, 3.0));
  EXPECT_FALSE(points[0].has_sigma);
  EXPECT_EQ(points[0].sigma_in_world_m, Eigen::Vector3d::Zero());
  EXPECT_EQ(points[1].id, "P2");
  EXPECT_EQ(points[1].point_in_world_m, Eigen::Vector3d(1000.0, 0.0, -0.125));
}

TEST(ReadControlPointsCsv, ReadsSigmasInAnyColumnOrder) {
  const std::vector<ControlPoint> points = ReadText(
      "sigma_z_m,z_m,id,sigma_x_m,y_m,x_m,sigma_y_m\n"
      "0.03,3,P1,0.01,2,1,0.02\n"
      ",6,P2,,5,4,\n");
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].point_in_world_m, Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_TRUE(points[0].has_sigma);
  EXPECT_EQ(points[0].sigma_in_world_m, Eigen::Vector3d(0.01, 0.02, 0.03));
  EXPECT_EQ(points[1].point_in_world_m, Eigen::Vector3d(4.0, 5.0, 6.0));
  EXPECT_FALSE(points[1].has_sigma);
  EXPECT_EQ(points[1].sigma_in_world_m, Eigen::Vector3d::Zero());
}

TEST(ReadControlPointsCsv, QuotedIdsMayHoldCommasQuotesAndSpaces) {
  const std::vector<ControlPoint> points = ReadText(
      "id,x_m,y_m,z_m\n"
      "\"wall, north \"\"A\"\"\",1,2,3\n"
      "\" 7 \",4,5,6\n");
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].id, "wall, north \"A\"");
  EXPECT_EQ(points[1].id, " 7 ");
}

TEST(ReadControlPointsCsv, ExtraColumnsAreIgnoredWithAWarning) {
  std::vector<std::string> warnings;
  const std::vector<ControlPoint> points = ReadText(
      "# header on line 2\n"
      "id,colour,x_m,y_m,z_m,surveyor\n"
      "P1,red,1,2,3,ann\n",
      &warnings);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].point_in_world_m, Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_EQ(warnings, (std::vector<std::string>{
                          "control_points.csv:2: column colour: unknown column, ignored",
                          "control_points.csv:2: column surveyor: unknown column, ignored"}));
  EXPECT_NO_THROW(ReadText("id,colour,x_m,y_m,z_m\nP1,red,1,2,3\n"));  // warnings not wanted
}

TEST(ReadControlPointsCsv, MissingColumnsAreErrorsAtTheHeaderLine) {
  EXPECT_TRUE(ReadFails("\nid,y_m,z_m\nP1,2,3\n", 2, "column x_m",
                        "missing required column (the header has: id, y_m, z_m)"));
  EXPECT_TRUE(ReadFails("x_m,y_m,z_m\n1,2,3\n", 1, "column id", "missing required column"));
  EXPECT_TRUE(ReadFails("id,x_m,y_m,z_m,sigma_x_m,sigma_z_m\nP1,1,2,3,1,1\n", 1, "column sigma_y_m",
                        "sigma_x_m, sigma_y_m and sigma_z_m come together"));
}

TEST(ReadControlPointsCsv, BadValuesNameLineAndColumn) {
  const std::string header = "id,x_m,y_m,z_m,sigma_x_m,sigma_y_m,sigma_z_m\n";
  const std::string good = "P1,1,2,3,0.1,0.1,0.1\n";
  EXPECT_TRUE(ReadFails(header + good + "P2,1,abc,3,0.1,0.1,0.1\n", 3, "column y_m",
                        "'abc' is not a number"));
  EXPECT_TRUE(ReadFails(header + good + "P2,nan,2,3,0.1,0.1,0.1\n", 3, "column x_m",
                        "'nan' is not a finite number"));
  EXPECT_TRUE(ReadFails(header + good + "P2,1,2,-inf,0.1,0.1,0.1\n", 3, "column z_m",
                        "'-inf' is not a finite number"));
  EXPECT_TRUE(ReadFails(header + good + "P2,1,2,,0.1,0.1,0.1\n", 3, "column z_m",
                        "empty, a number is required"));
  EXPECT_TRUE(ReadFails(header + good + "P2,1,2,3,0.1,-0.1,0.1\n", 3, "column sigma_y_m",
                        "must be positive, got -0.1"));
  EXPECT_TRUE(ReadFails(header + good + "P2,1,2,3,0.1,0.1,0\n", 3, "column sigma_z_m",
                        "must be positive, got 0"));
  EXPECT_TRUE(ReadFails(header + good + "P2,1,2,3,0.1,,0.1\n", 3, "column sigma_y_m",
                        "give all three or none"));
  EXPECT_TRUE(ReadFails(header + good + ",1,2,3,,,\n", 3, "column id", "empty"));
}

TEST(ReadControlPointsCsv, DuplicateIdsNameBothLines) {
  EXPECT_TRUE(
      ReadFails("id,x_m,y_m,z_m\n"
                "P1,1,2,3\n"
                "P2,1,2,3\n"
                "# comment\n"
                "P1,4,5,6\n",
                5, "column id", "duplicate id 'P1' (first on line 2)"));
}

TEST(ReadControlPointsCsv, EmptyOrHeaderOnlyFilesAreErrors) {
  EXPECT_TRUE(ReadFails("", 0, "", "file is empty: expected the header id,x_m,y_m,z_m"));
  EXPECT_TRUE(ReadFails("# nothing\n\n", 0, "", "file is empty"));
  EXPECT_TRUE(ReadFails("# c\nid,x_m,y_m,z_m\n# c\n", 2, "",
                        "no control points (the file has a header only)"));
}

TEST(ReadControlPointsCsv, ReadsTheFixtureFile) {
  std::vector<std::string> warnings;
  const std::string path = std::string(BORESIGHT_TEST_DATA_DIR) + "/io/control_points.csv";
  const std::vector<ControlPoint> points = ReadControlPointsCsv(path, &warnings);
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[0].id, "F1");
  EXPECT_EQ(points[0].point_in_world_m, Eigen::Vector3d(12.304, 3.118, 1.502));
  EXPECT_EQ(points[0].sigma_in_world_m, Eigen::Vector3d(0.002, 0.002, 0.003));
  EXPECT_EQ(points[2].id, "door, left");
  EXPECT_FALSE(points[3].has_sigma);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], path + ":4: column remark: unknown column, ignored");
}

TEST(ReadControlPointsCsv, BadFixtureFileNamesFileLineAndColumn) {
  const std::string path = std::string(BORESIGHT_TEST_DATA_DIR) + "/io/control_points_bad.csv";
  EXPECT_TRUE(ThrowsInputError([&] { ReadControlPointsCsv(path); }, path, 5, "column id",
                               "duplicate id 'B2' (first on line 3)"));
}

TEST(ReadControlPointsCsv, MissingFileIsNamed) {
  const std::string path = std::string(BORESIGHT_TEST_DATA_DIR) + "/io/no_such_file.csv";
  EXPECT_TRUE(ThrowsInputError([&] { ReadControlPointsCsv(path); }, path, 0, "", "no such file"));
  const std::string folder = std::string(BORESIGHT_TEST_DATA_DIR) + "/io";
  EXPECT_TRUE(
      ThrowsInputError([&] { ReadControlPointsCsv(folder); }, folder, 0, "", "is a directory"));
}

std::vector<ControlPoint> RandomControlPoints(int count, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> coordinate(-5e5, 5e5);
  std::uniform_real_distribution<double> sigma(1e-4, 0.5);
  const std::vector<std::string> awkward_ids = {"a,b", "say \"x\"", " lead", "#7", "tail\t", "ok"};
  std::vector<ControlPoint> points;
  for (int i = 0; i < count; ++i) {
    ControlPoint point;
    point.id = awkward_ids[i % awkward_ids.size()] + std::to_string(i);
    point.point_in_world_m =
        Eigen::Vector3d(coordinate(random), coordinate(random) * 1e-7, coordinate(random) / 3.0);
    point.has_sigma = i % 3 != 0;
    if (point.has_sigma) {
      point.sigma_in_world_m = Eigen::Vector3d(sigma(random), sigma(random), sigma(random));
    }
    points.push_back(point);
  }
  return points;
}

void ExpectSamePoints(const std::vector<ControlPoint>& actual,
                      const std::vector<ControlPoint>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(actual[i].id, expected[i].id);
    EXPECT_EQ(actual[i].point_in_world_m, expected[i].point_in_world_m) << expected[i].id;
    EXPECT_EQ(actual[i].sigma_in_world_m, expected[i].sigma_in_world_m) << expected[i].id;
    EXPECT_EQ(actual[i].has_sigma, expected[i].has_sigma) << expected[i].id;
  }
}

TEST(WriteControlPointsCsv, RoundTripsExactly) {
  const std::vector<ControlPoint> points = RandomControlPoints(60, 7);
  std::ostringstream out;
  WriteControlPointsCsv(out, points);
  std::vector<std::string> warnings;
  ExpectSamePoints(ReadText(out.str(), &warnings), points);
  EXPECT_TRUE(warnings.empty());
}

TEST(WriteControlPointsCsv, OmitsSigmaColumnsWhenNoPointHasOne) {
  std::vector<ControlPoint> points = RandomControlPoints(3, 8);
  for (ControlPoint& point : points) {
    point.has_sigma = false;
    point.sigma_in_world_m.setZero();
  }
  std::ostringstream out;
  WriteControlPointsCsv(out, points);
  EXPECT_NE(out.str().find("\nid,x_m,y_m,z_m\n"), std::string::npos) << out.str();
  EXPECT_EQ(out.str().find("sigma_"), std::string::npos);
  ExpectSamePoints(ReadText(out.str()), points);
}

TEST(WriteControlPointsCsv, RejectsValuesThatWouldNotReadBack) {
  std::ostringstream out;
  ControlPoint point;
  point.id = "P1";
  point.point_in_world_m = Eigen::Vector3d(1.0, std::nan(""), 3.0);
  EXPECT_THROW(WriteControlPointsCsv(out, {point}), std::invalid_argument);
  point.point_in_world_m.y() = 2.0;
  point.has_sigma = true;
  point.sigma_in_world_m = Eigen::Vector3d(0.1, 0.0, 0.1);
  EXPECT_THROW(WriteControlPointsCsv(out, {point}), std::invalid_argument);
  point.has_sigma = false;
  point.id.clear();
  EXPECT_THROW(WriteControlPointsCsv(out, {point}), std::invalid_argument);
}

}  // namespace
}  // namespace boresight
