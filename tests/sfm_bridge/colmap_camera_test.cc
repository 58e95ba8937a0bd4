#include "sfm_bridge/colmap_camera.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "calib/camera/camera.h"

namespace boresight {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::vector<ColmapCamera> ReadText(const std::string& text) {
  std::istringstream input(text);
  return ReadColmapCamerasText(input, "cams.txt");
}

// The message of the std::runtime_error the reader throws for `text`, or "" when it does not.
std::string ReadError(const std::string& text) {
  try {
    ReadText(text);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

std::string MappingError(const ColmapCamera& camera) {
  try {
    IntrinsicsFromColmap(camera);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

// COLMAP's ImgFromCam for the six models that map onto ours, written after
// src/colmap/sensor/models/{pinhole,radial,opencv}.h: pixels in COLMAP's convention.
Eigen::Vector2d ColmapImgFromCam(const ColmapCamera& camera, const Eigen::Vector3d& point_in_cam) {
  const std::vector<double>& p = camera.params;
  const double u = point_in_cam.x() / point_in_cam.z();
  const double v = point_in_cam.y() / point_in_cam.z();
  const double u2 = u * u;
  const double v2 = v * v;
  const double uv = u * v;
  const double r2 = u2 + v2;
  double f1 = 0.0, f2 = 0.0, c1 = 0.0, c2 = 0.0, du = 0.0, dv = 0.0;
  if (camera.model == "SIMPLE_PINHOLE" || camera.model == "SIMPLE_RADIAL" ||
      camera.model == "RADIAL") {
    f1 = f2 = p[0];
    c1 = p[1];
    c2 = p[2];
    double radial = 0.0;
    if (camera.model == "SIMPLE_RADIAL") radial = p[3] * r2;
    if (camera.model == "RADIAL") radial = p[3] * r2 + p[4] * r2 * r2;
    du = u * radial;
    dv = v * radial;
  } else {
    f1 = p[0];
    f2 = p[1];
    c1 = p[2];
    c2 = p[3];
    if (camera.model == "OPENCV") {
      const double radial = p[4] * r2 + p[5] * r2 * r2;
      du = u * radial + 2.0 * p[6] * uv + p[7] * (r2 + 2.0 * u2);
      dv = v * radial + 2.0 * p[7] * uv + p[6] * (r2 + 2.0 * v2);
    } else if (camera.model == "FULL_OPENCV") {
      const double r4 = r2 * r2;
      const double r6 = r4 * r2;
      const double radial =
          (1.0 + p[4] * r2 + p[5] * r4 + p[8] * r6) / (1.0 + p[9] * r2 + p[10] * r4 + p[11] * r6);
      du = u * radial + 2.0 * p[6] * uv + p[7] * (r2 + 2.0 * u2) - u;
      dv = v * radial + 2.0 * p[7] * uv + p[6] * (r2 + 2.0 * v2) - v;
    }
  }
  return {f1 * (u + du) + c1, f2 * (v + dv) + c2};
}

TEST(ColmapPixels, CentreOfTheTopLeftPixelIsHalfAPixelInCOLMAP) {
  EXPECT_EQ(ColmapPixelFromPixel(Eigen::Vector2d(0.0, 0.0)), Eigen::Vector2d(0.5, 0.5));
  EXPECT_EQ(PixelFromColmapPixel(Eigen::Vector2d(0.5, 0.5)), Eigen::Vector2d(0.0, 0.0));
  // COLMAP's image corner (0, 0) is the project's (-0.5, -0.5), the edge ContainsPixel accepts.
  EXPECT_EQ(PixelFromColmapPixel(Eigen::Vector2d(0.0, 0.0)), Eigen::Vector2d(-0.5, -0.5));
  EXPECT_EQ(PixelFromColmapPixel(Eigen::Vector2d(1296.0, 1936.0)), Eigen::Vector2d(1295.5, 1935.5));
}

TEST(ColmapModelNumParams, CountsOfCOLMAPsModels) {
  EXPECT_EQ(ColmapModelNumParams("SIMPLE_PINHOLE"), 3);
  EXPECT_EQ(ColmapModelNumParams("PINHOLE"), 4);
  EXPECT_EQ(ColmapModelNumParams("SIMPLE_RADIAL"), 4);
  EXPECT_EQ(ColmapModelNumParams("RADIAL"), 5);
  EXPECT_EQ(ColmapModelNumParams("OPENCV"), 8);
  EXPECT_EQ(ColmapModelNumParams("OPENCV_FISHEYE"), 8);
  EXPECT_EQ(ColmapModelNumParams("FULL_OPENCV"), 12);
  EXPECT_EQ(ColmapModelNumParams("FOV"), 5);
  EXPECT_EQ(ColmapModelNumParams("SIMPLE_RADIAL_FISHEYE"), 4);
  EXPECT_EQ(ColmapModelNumParams("RADIAL_FISHEYE"), 5);
  EXPECT_EQ(ColmapModelNumParams("THIN_PRISM_FISHEYE"), 12);
  EXPECT_FALSE(ColmapModelNumParams("opencv").has_value());  // names are case-sensitive
  EXPECT_FALSE(ColmapModelNumParams("").has_value());
}

TEST(ReadColmapCamerasText, RealLundDoorFile) {
  const std::string path = std::string(BORESIGHT_TEST_DATA_DIR) + "/colmap/cameras.txt";
  std::ifstream input(path);
  ASSERT_TRUE(input.is_open()) << path;
  const std::vector<ColmapCamera> cameras = ReadColmapCamerasText(input, path);
  ASSERT_EQ(cameras.size(), 1u);
  const ColmapCamera& camera = cameras[0];
  EXPECT_EQ(camera.camera_id, 1u);
  EXPECT_EQ(camera.model, "SIMPLE_RADIAL");
  EXPECT_EQ(camera.width_px, 1296);
  EXPECT_EQ(camera.height_px, 1936);
  EXPECT_THAT(camera.params, ElementsAre(2435.38, 648.0, 968.0, -0.0336422));

  // COLMAP's principal point (width / 2, height / 2) is the image centre, which is
  // ((width - 1) / 2, (height - 1) / 2) in the project's pixels.
  const CameraIntrinsics intrinsics = IntrinsicsFromColmap(camera);
  EXPECT_EQ(intrinsics.width_px, 1296);
  EXPECT_EQ(intrinsics.height_px, 1936);
  EXPECT_EQ(intrinsics.fx_px, 2435.38);
  EXPECT_EQ(intrinsics.fy_px, 2435.38);
  EXPECT_EQ(intrinsics.cx_px, 647.5);
  EXPECT_EQ(intrinsics.cy_px, 967.5);
  EXPECT_EQ(intrinsics.cx_px, (intrinsics.width_px - 1) / 2.0);
  EXPECT_EQ(intrinsics.cy_px, (intrinsics.height_px - 1) / 2.0);
  EXPECT_EQ(intrinsics.k1, -0.0336422);
  EXPECT_EQ(intrinsics.k2, 0.0);
  EXPECT_EQ(intrinsics.p1, 0.0);
  EXPECT_EQ(intrinsics.p2, 0.0);
  EXPECT_EQ(intrinsics.k3, 0.0);

  const ColmapCamera back = ColmapFromIntrinsics(intrinsics, 1);
  EXPECT_EQ(back.model, "SIMPLE_RADIAL");
  EXPECT_EQ(back.params, camera.params);

  // Written and read again: the same line of numbers.
  std::ostringstream output;
  WriteColmapCamerasText(output, cameras);
  EXPECT_THAT(output.str(), HasSubstr("\n1 SIMPLE_RADIAL 1296 1936 2435.38 648 968 -0.0336422\n"));
  const std::vector<ColmapCamera> reread = ReadText(output.str());
  ASSERT_EQ(reread.size(), 1u);
  EXPECT_EQ(reread[0].params, camera.params);
}

TEST(ReadColmapCamerasText, SkipsCommentsBlankLinesAndAcceptsTabsAndCrLf) {
  const std::vector<ColmapCamera> cameras = ReadText(
      "# header\r\n"
      "\r\n"
      "   # indented comment\n"
      "7\tPINHOLE 640 480 500 510 320 240\r\n"
      "  \t \n"
      "3 SIMPLE_PINHOLE 100 50 80.5 50 25");
  ASSERT_EQ(cameras.size(), 2u);
  EXPECT_EQ(cameras[0].camera_id, 7u);
  EXPECT_EQ(cameras[0].model, "PINHOLE");
  EXPECT_THAT(cameras[0].params, ElementsAre(500.0, 510.0, 320.0, 240.0));
  EXPECT_EQ(cameras[1].camera_id, 3u);
  EXPECT_THAT(cameras[1].params, ElementsAre(80.5, 50.0, 25.0));
  EXPECT_TRUE(ReadText("").empty());
  EXPECT_TRUE(ReadText("# Number of cameras: 0\n").empty());
  EXPECT_EQ(ReadText("4294967295 SIMPLE_PINHOLE 10 10 5 5 5\n")[0].camera_id, 4294967295u);
}

TEST(ReadColmapCamerasText, EveryErrorNamesSourceLineAndReason) {
  const std::string header = "# Camera list\n# second comment\n";
  // Each bad line is line 3 or 4 of its text.
  struct Case {
    std::string text;
    std::string where;
    std::string reason;
  };
  const std::vector<Case> cases = {
      {header + "1 PINHOLE 640 480\n", "cams.txt:3: ", "takes 4 parameters"},
      {header + "1 PINHOLE 640\n", "cams.txt:3: ", "got 3 field(s)"},
      {header + "1 FISHEYE_SPECIAL 640 480 1 2 3\n",
       "cams.txt:3: ", "unknown camera model 'FISHEYE_SPECIAL'"},
      {header + "1 OPENCV 640 480 500 500 320 240 0.1 0.01 0.001\n",
       "cams.txt:3: ", "model OPENCV takes 8 parameters (fx, fy, cx, cy, k1, k2, p1, p2), got 7"},
      {header + "1 SIMPLE_RADIAL 640 480 500 320 240 0.1 0.2\n",
       "cams.txt:3: ", "takes 4 parameters (f, cx, cy, k), got 5"},
      {header + "1 PINHOLE 640 480 500 5O0 320 240\n",
       "cams.txt:3: ", "parameter 2 '5O0' is not a finite number"},
      {header + "1 PINHOLE 640 480 500 500 320,5 240\n",
       "cams.txt:3: ", "parameter 3 '320,5' is not a finite number"},
      {header + "1 PINHOLE 640 480 500 nan 320 240\n",
       "cams.txt:3: ", "parameter 2 'nan' is not a finite number"},
      {header + "1 PINHOLE 640 480 500 500 320 inf\n",
       "cams.txt:3: ", "parameter 4 'inf' is not a finite number"},
      {header + "1 PINHOLE 640 480 500 500 320 240\n2 PINHOLE 64 48 50 50 32 24\n"
                "1 SIMPLE_PINHOLE 64 48 50 32 24\n",
       "cams.txt:5: ", "duplicate camera id 1 (first defined on line 3)"},
      {header + "-1 PINHOLE 640 480 500 500 320 240\n",
       "cams.txt:3: ", "camera id '-1' is not an unsigned 32-bit integer"},
      {header + "4294967296 PINHOLE 640 480 500 500 320 240\n",
       "cams.txt:3: ", "camera id '4294967296' is not an unsigned 32-bit integer"},
      {header + "x1 PINHOLE 640 480 500 500 320 240\n", "cams.txt:3: ", "camera id 'x1' is not"},
      {header + "1 PINHOLE 640.5 480 500 500 320 240\n",
       "cams.txt:3: ", "width '640.5' is not a positive integer"},
      {header + "1 PINHOLE 0 480 500 500 320 240\n",
       "cams.txt:3: ", "width '0' is not a positive integer"},
      {header + "\n1 PINHOLE 640 -480 500 500 320 240\n",
       "cams.txt:4: ", "height '-480' is not a positive integer"},
  };
  for (const Case& test_case : cases) {
    const std::string message = ReadError(test_case.text);
    EXPECT_THAT(message, HasSubstr(test_case.where)) << test_case.text;
    EXPECT_THAT(message, HasSubstr(test_case.reason)) << test_case.text;
  }
}

TEST(IntrinsicsFromColmap, EveryMappedModelProjectsLikeCOLMAPShiftedByHalfAPixel) {
  const std::vector<std::string> lines = {
      "1 SIMPLE_PINHOLE 1200 800 1000.5 600.25 399.75",
      "2 PINHOLE 1200 800 1000.5 1003.25 600.25 399.75",
      "3 SIMPLE_RADIAL 1200 800 1000.5 600.25 399.75 -0.11",
      "4 RADIAL 1200 800 1000.5 600.25 399.75 -0.11 0.04",
      "5 OPENCV 1200 800 1000.5 1003.25 600.25 399.75 -0.11 0.04 0.0012 -0.0007",
      "6 FULL_OPENCV 1200 800 1000.5 1003.25 600.25 399.75 -0.11 0.04 0.0012 -0.0007 0.013 0 0 0",
  };
  std::mt19937 generator(41);
  std::uniform_real_distribution<double> lateral(-0.6, 0.6);
  std::uniform_real_distribution<double> depth(1.0, 30.0);
  for (const std::string& line : lines) {
    const std::vector<ColmapCamera> cameras = ReadText(line + "\n");
    ASSERT_EQ(cameras.size(), 1u);
    const ColmapCamera& camera = cameras[0];
    const CameraIntrinsics intrinsics = IntrinsicsFromColmap(camera);
    const auto params = intrinsics.ToParams();
    for (int i = 0; i < 200; ++i) {
      const double z = depth(generator);
      const Eigen::Vector3d point_in_cam(lateral(generator) * z, lateral(generator) * z, z);
      Eigen::Vector2d pixel_px;
      ASSERT_TRUE(ProjectPointInCam(params.data(), point_in_cam.data(), pixel_px.data()));
      const Eigen::Vector2d colmap_px = ColmapImgFromCam(camera, point_in_cam);
      EXPECT_LE((ColmapPixelFromPixel(pixel_px) - colmap_px).norm(), 1e-9) << line;
    }
  }
}

TEST(IntrinsicsFromColmap, FieldsOfEachModel) {
  const CameraIntrinsics opencv = IntrinsicsFromColmap(
      ReadText("5 OPENCV 1200 800 1000 1001 600 400 -0.1 0.04 0.001 -0.002")[0]);
  EXPECT_EQ(opencv.fx_px, 1000.0);
  EXPECT_EQ(opencv.fy_px, 1001.0);
  EXPECT_EQ(opencv.cx_px, 599.5);
  EXPECT_EQ(opencv.cy_px, 399.5);
  EXPECT_EQ(opencv.k1, -0.1);
  EXPECT_EQ(opencv.k2, 0.04);
  EXPECT_EQ(opencv.p1, 0.001);
  EXPECT_EQ(opencv.p2, -0.002);
  EXPECT_EQ(opencv.k3, 0.0);

  const CameraIntrinsics full = IntrinsicsFromColmap(
      ReadText("6 FULL_OPENCV 1200 800 1000 1001 600 400 -0.1 0.04 0.001 -0.002 0.02 0 0 0")[0]);
  EXPECT_EQ(full.k3, 0.02);
  EXPECT_EQ(full.p2, -0.002);

  const CameraIntrinsics radial =
      IntrinsicsFromColmap(ReadText("4 RADIAL 1200 800 1000 600 400 -0.1 0.04")[0]);
  EXPECT_EQ(radial.fx_px, 1000.0);
  EXPECT_EQ(radial.fy_px, 1000.0);
  EXPECT_EQ(radial.k1, -0.1);
  EXPECT_EQ(radial.k2, 0.04);
  EXPECT_EQ(radial.p1, 0.0);

  const CameraIntrinsics pinhole =
      IntrinsicsFromColmap(ReadText("2 PINHOLE 1200 800 1000 1001 600 400")[0]);
  EXPECT_EQ(pinhole.fy_px, 1001.0);
  EXPECT_EQ(pinhole.k1, 0.0);
}

TEST(IntrinsicsFromColmap, ModelsThatDoNotMapAreClearErrors) {
  const std::vector<std::string> lines = {
      "11 OPENCV_FISHEYE 1200 800 1000 1000 600 400 0.1 0.01 0.001 0.0001",
      "12 FOV 1200 800 1000 1000 600 400 0.9",
      "13 SIMPLE_RADIAL_FISHEYE 1200 800 1000 600 400 0.1",
      "14 RADIAL_FISHEYE 1200 800 1000 600 400 0.1 0.01",
      "15 THIN_PRISM_FISHEYE 1200 800 1000 1000 600 400 0.1 0.01 0 0 0 0 0.001 0.001",
  };
  for (const std::string& line : lines) {
    const std::vector<ColmapCamera> cameras = ReadText(line);  // COLMAP models: read fine
    ASSERT_EQ(cameras.size(), 1u);
    const std::string message = MappingError(cameras[0]);
    EXPECT_THAT(message, HasSubstr("COLMAP camera " + std::to_string(cameras[0].camera_id) + " (" +
                                   cameras[0].model + ")"));
    EXPECT_THAT(message, HasSubstr("does not map onto the pinhole + Brown-Conrady model"));
  }
}

TEST(IntrinsicsFromColmap, FullOpenCvWithRationalTermsIsAnErrorNamingTheCamera) {
  const ColmapCamera camera =
      ReadText("9 FULL_OPENCV 1200 800 1000 1000 600 400 -0.1 0.04 0 0 0.02 0.001 0 0")[0];
  const std::string message = MappingError(camera);
  EXPECT_THAT(message, HasSubstr("COLMAP camera 9 (FULL_OPENCV)"));
  EXPECT_THAT(message, HasSubstr("k4 = 0.001, k5 = 0, k6 = 0"));
  EXPECT_THAT(MappingError(ReadText(
                  "9 FULL_OPENCV 1200 800 1000 1000 600 400 -0.1 0.04 0 0 0.02 0 0 -1e-05")[0]),
              HasSubstr("k6 = -1e-05"));
}

TEST(IntrinsicsFromColmap, InvalidCamerasAreErrorsNamingTheCamera) {
  ColmapCamera camera;
  camera.camera_id = 21;
  camera.model = "PINHOLE";
  camera.width_px = 640;
  camera.height_px = 480;
  camera.params = {500.0, 500.0, 320.0};
  EXPECT_THAT(MappingError(camera), HasSubstr("COLMAP camera 21 (PINHOLE): 4 parameters"));
  camera.params = {500.0, -500.0, 320.0, 240.0};
  EXPECT_THAT(MappingError(camera), HasSubstr("COLMAP camera 21 (PINHOLE)"));
  EXPECT_THAT(MappingError(camera), HasSubstr("fy_px = -500"));
  camera.model = "KANNALA";
  EXPECT_THAT(MappingError(camera), HasSubstr("unknown camera model"));
}

CameraIntrinsics BaseIntrinsics() {
  CameraIntrinsics intrinsics;
  intrinsics.width_px = 4000;
  intrinsics.height_px = 3000;
  intrinsics.fx_px = 3100.25;
  intrinsics.fy_px = 3100.25;
  intrinsics.cx_px = 1999.5;
  intrinsics.cy_px = 1499.5;
  return intrinsics;
}

TEST(ColmapFromIntrinsics, ChoosesTheSmallestExactModel) {
  CameraIntrinsics intrinsics = BaseIntrinsics();
  ColmapCamera camera = ColmapFromIntrinsics(intrinsics, 4);
  EXPECT_EQ(camera.camera_id, 4u);
  EXPECT_EQ(camera.width_px, 4000);
  EXPECT_EQ(camera.height_px, 3000);
  EXPECT_EQ(camera.model, "SIMPLE_PINHOLE");
  EXPECT_THAT(camera.params, ElementsAre(3100.25, 2000.0, 1500.0));

  intrinsics.fy_px = 3101.0;
  camera = ColmapFromIntrinsics(intrinsics, 4);
  EXPECT_EQ(camera.model, "PINHOLE");
  EXPECT_THAT(camera.params, ElementsAre(3100.25, 3101.0, 2000.0, 1500.0));

  intrinsics.fy_px = intrinsics.fx_px;
  intrinsics.k1 = -0.05;
  EXPECT_EQ(ColmapFromIntrinsics(intrinsics, 4).model, "SIMPLE_RADIAL");
  intrinsics.k2 = 0.01;
  EXPECT_EQ(ColmapFromIntrinsics(intrinsics, 4).model, "RADIAL");
  intrinsics.k1 = 0.0;  // k2 alone still needs RADIAL
  camera = ColmapFromIntrinsics(intrinsics, 4);
  EXPECT_EQ(camera.model, "RADIAL");
  EXPECT_THAT(camera.params, ElementsAre(3100.25, 2000.0, 1500.0, 0.0, 0.01));

  intrinsics.fy_px = 3101.0;  // radial distortion with two focal lengths
  EXPECT_EQ(ColmapFromIntrinsics(intrinsics, 4).model, "OPENCV");
  intrinsics.fy_px = intrinsics.fx_px;
  intrinsics.p2 = 1e-4;  // tangential distortion
  camera = ColmapFromIntrinsics(intrinsics, 4);
  EXPECT_EQ(camera.model, "OPENCV");
  EXPECT_THAT(camera.params, ElementsAre(3100.25, 3100.25, 2000.0, 1500.0, 0.0, 0.01, 0.0, 1e-4));

  intrinsics.p2 = 0.0;
  intrinsics.k3 = 0.003;
  camera = ColmapFromIntrinsics(intrinsics, 4);
  EXPECT_EQ(camera.model, "FULL_OPENCV");
  EXPECT_THAT(camera.params, ElementsAre(3100.25, 3100.25, 2000.0, 1500.0, 0.0, 0.01, 0.0, 0.0,
                                         0.003, 0.0, 0.0, 0.0));

  intrinsics.fx_px = 0.0;
  EXPECT_THROW(ColmapFromIntrinsics(intrinsics, 4), std::invalid_argument);
}

TEST(ColmapCameras, IntrinsicsRoundTripThroughTextForEveryModel) {
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> focal(800.0, 6000.0);
  std::uniform_real_distribution<double> centre(0.3, 0.7);
  std::uniform_real_distribution<double> coefficient(-0.2, 0.2);
  std::vector<CameraIntrinsics> originals;
  for (int i = 0; i < 60; ++i) {
    CameraIntrinsics intrinsics;
    intrinsics.width_px = 3000 + i;
    intrinsics.height_px = 2000 + 2 * i;
    intrinsics.fx_px = focal(generator);
    intrinsics.fy_px = ((i / 6) % 2 == 0) ? intrinsics.fx_px : focal(generator);
    intrinsics.cx_px = centre(generator) * intrinsics.width_px;
    intrinsics.cy_px = centre(generator) * intrinsics.height_px;
    const int kind = i % 6;  // which distortion terms are set
    if (kind >= 1) intrinsics.k1 = coefficient(generator);
    if (kind >= 2) intrinsics.k2 = coefficient(generator);
    if (kind >= 3) intrinsics.p1 = 0.01 * coefficient(generator);
    if (kind >= 4) intrinsics.p2 = 0.01 * coefficient(generator);
    if (kind >= 5) intrinsics.k3 = coefficient(generator);
    originals.push_back(intrinsics);
  }
  std::vector<ColmapCamera> cameras;
  for (size_t i = 0; i < originals.size(); ++i) {
    cameras.push_back(ColmapFromIntrinsics(originals[i], static_cast<uint32_t>(100 + i)));
  }
  std::ostringstream output;
  WriteColmapCamerasText(output, cameras);
  EXPECT_THAT(output.str(), HasSubstr("# Number of cameras: 60\n"));
  const std::vector<ColmapCamera> reread = ReadText(output.str());
  ASSERT_EQ(reread.size(), originals.size());
  std::set<std::string> models;
  for (size_t i = 0; i < originals.size(); ++i) {
    EXPECT_EQ(reread[i].camera_id, cameras[i].camera_id);
    EXPECT_EQ(reread[i].model, cameras[i].model);
    EXPECT_EQ(reread[i].params, cameras[i].params);  // the text is exact
    models.insert(reread[i].model);
    const CameraIntrinsics back = IntrinsicsFromColmap(reread[i]);
    const CameraIntrinsics& original = originals[i];
    EXPECT_EQ(back.width_px, original.width_px);
    EXPECT_EQ(back.height_px, original.height_px);
    EXPECT_EQ(back.fx_px, original.fx_px);
    EXPECT_EQ(back.fy_px, original.fy_px);
    // +0.5 then -0.5 may round the last bit.
    EXPECT_DOUBLE_EQ(back.cx_px, original.cx_px);
    EXPECT_DOUBLE_EQ(back.cy_px, original.cy_px);
    EXPECT_EQ(back.k1, original.k1);
    EXPECT_EQ(back.k2, original.k2);
    EXPECT_EQ(back.p1, original.p1);
    EXPECT_EQ(back.p2, original.p2);
    EXPECT_EQ(back.k3, original.k3);
  }
  EXPECT_EQ(models, (std::set<std::string>{"SIMPLE_PINHOLE", "PINHOLE", "SIMPLE_RADIAL", "RADIAL",
                                           "OPENCV", "FULL_OPENCV"}));
}

TEST(WriteColmapCamerasText, RejectsCamerasThatWouldNotReadBack) {
  ColmapCamera good;
  good.camera_id = 1;
  good.model = "PINHOLE";
  good.width_px = 640;
  good.height_px = 480;
  good.params = {500.0, 500.0, 320.0, 240.0};
  const auto write_error = [](const std::vector<ColmapCamera>& cameras) -> std::string {
    std::ostringstream output;
    try {
      WriteColmapCamerasText(output, cameras);
    } catch (const std::invalid_argument& error) {
      EXPECT_TRUE(output.str().empty());  // nothing written
      return error.what();
    }
    return "";
  };
  EXPECT_EQ(write_error({good}), "");
  ColmapCamera bad = good;
  bad.model = "PINHOLE_X";
  EXPECT_THAT(write_error({good, bad}), HasSubstr("unknown camera model 'PINHOLE_X'"));
  bad = good;
  bad.params.pop_back();
  EXPECT_THAT(write_error({bad}), HasSubstr("takes 4 parameters, got 3"));
  bad = good;
  bad.height_px = 0;
  EXPECT_THAT(write_error({bad}), HasSubstr("not positive"));
  bad = good;
  bad.params[1] = std::numeric_limits<double>::infinity();
  EXPECT_THAT(write_error({bad}), HasSubstr("parameter 2 is not finite"));
  EXPECT_THAT(write_error({good, good}), HasSubstr("duplicate camera id"));
}

}  // namespace
}  // namespace boresight
