#include "io/camera_yaml.h"

#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "expect_input_error.h"

namespace boresight {
namespace {

const char kSource[] = "camera.yaml";

CameraIntrinsics ReadText(const std::string& text) {
  std::istringstream in(text);
  return ReadCameraYaml(in, kSource);
}

::testing::AssertionResult ReadFails(const std::string& text, int line, const std::string& key,
                                     const std::string& reason_part) {
  return ThrowsInputError([&] { ReadText(text); }, kSource, line, key, reason_part);
}

// Lines 1-7 hold the required keys.
const std::string kRequired =
    "model: opencv\n"
    "width_px: 6000\n"
    "height_px: 4000\n"
    "fx_px: 3021.5\n"
    "fy_px: 3020.25\n"
    "cx_px: 2999.5\n"
    "cy_px: 1999.5\n";

void ExpectSameCamera(const CameraIntrinsics& a, const CameraIntrinsics& b) {
  EXPECT_EQ(a.width_px, b.width_px);
  EXPECT_EQ(a.height_px, b.height_px);
  EXPECT_EQ(a.ToParams(), b.ToParams());
}

TEST(ReadCameraYaml, ReadsEveryKey) {
  const CameraIntrinsics camera = ReadText(kRequired +
                                           "k1: -0.12\n"
                                           "k2: 0.05\n"
                                           "p1: 1e-4\n"
                                           "p2: -2e-4\n"
                                           "k3: 0.001\n");
  EXPECT_EQ(camera.width_px, 6000);
  EXPECT_EQ(camera.height_px, 4000);
  EXPECT_EQ(camera.fx_px, 3021.5);
  EXPECT_EQ(camera.fy_px, 3020.25);
  EXPECT_EQ(camera.cx_px, 2999.5);
  EXPECT_EQ(camera.cy_px, 1999.5);
  EXPECT_EQ(camera.k1, -0.12);
  EXPECT_EQ(camera.k2, 0.05);
  EXPECT_EQ(camera.p1, 1e-4);
  EXPECT_EQ(camera.p2, -2e-4);
  EXPECT_EQ(camera.k3, 0.001);
}

TEST(ReadCameraYaml, MissingDistortionTermsAreZero) {
  const CameraIntrinsics camera = ReadText("# comment\n" + kRequired + "k2: 0.5  # sigma 0.1\n");
  EXPECT_EQ(camera.k1, 0.0);
  EXPECT_EQ(camera.k2, 0.5);
  EXPECT_EQ(camera.p1, 0.0);
  EXPECT_EQ(camera.p2, 0.0);
  EXPECT_EQ(camera.k3, 0.0);
}

TEST(ReadCameraYaml, ReadsTheFixtureFile) {
  const std::string path = std::string(BORESIGHT_TEST_DATA_DIR) + "/io/camera.yaml";
  const CameraIntrinsics camera = ReadCameraYaml(path);
  EXPECT_EQ(camera.width_px, 3872);
  EXPECT_EQ(camera.height_px, 2592);
  EXPECT_EQ(camera.fx_px, 2983.37);
  EXPECT_EQ(camera.cy_px, 1295.25);
  EXPECT_EQ(camera.k2, 0.0821);
  EXPECT_EQ(camera.k3, 0.0);
  EXPECT_TRUE(ThrowsInputError([] { ReadCameraYaml(std::string("no/such/camera.yaml")); },
                               "no/such/camera.yaml", 0, "", "no such file"));
}

TEST(ReadCameraYaml, UnknownAndDuplicateKeysAreErrorsWithTheirLine) {
  EXPECT_TRUE(ReadFails(kRequired + "k4: 0.1\n", 8, "k4", "unknown key (known keys: model,"));
  EXPECT_TRUE(ReadFails("# c\nfocal: 3000\n" + kRequired, 2, "focal", "unknown key"));
  EXPECT_TRUE(
      ReadFails(kRequired + "\nfx_px: 3000\n", 9, "fx_px", "duplicate key (first on line 4)"));
}

TEST(ReadCameraYaml, ModelMustBeOpencv) {
  EXPECT_TRUE(ReadFails("# c\nmodel: pinhole\nwidth_px: 10\n", 2, "model",
                        "'pinhole' is not supported (expected 'opencv')"));
  EXPECT_TRUE(ReadFails("width_px: 6000\n", 0, "model", "missing required key"));
}

TEST(ReadCameraYaml, RequiredKeysMustBePresent) {
  for (const std::string key : {"width_px", "height_px", "fx_px", "fy_px", "cx_px", "cy_px"}) {
    std::string text;
    std::istringstream lines(kRequired);
    for (std::string line; std::getline(lines, line);) {
      if (!line.starts_with(key + ":")) text += line + "\n";
    }
    EXPECT_TRUE(ReadFails(text, 0, key, "missing required key")) << key;
  }
}

TEST(ReadCameraYaml, ValuesAreCheckedWithKeyAndLine) {
  const auto replace = [](const std::string& key, const std::string& value) {
    std::string text;
    std::istringstream lines(kRequired + "k1: 0\n");
    for (std::string line; std::getline(lines, line);) {
      text += (line.starts_with(key + ":") ? key + ": " + value : line) + "\n";
    }
    return text;
  };
  EXPECT_TRUE(ReadFails(replace("width_px", "0"), 2, "width_px", "must be positive, got 0"));
  EXPECT_TRUE(ReadFails(replace("height_px", "-4000"), 3, "height_px", "must be positive"));
  EXPECT_TRUE(ReadFails(replace("width_px", "6000.5"), 2, "width_px", "is not an integer"));
  EXPECT_TRUE(ReadFails(replace("fx_px", "-3000"), 4, "fx_px", "must be positive, got -3000"));
  EXPECT_TRUE(ReadFails(replace("fy_px", "0"), 5, "fy_px", "must be positive"));
  EXPECT_TRUE(ReadFails(replace("cx_px", "abc"), 6, "cx_px", "'abc' is not a number"));
  EXPECT_TRUE(ReadFails(replace("cy_px", ".nan"), 7, "cy_px", "'.nan' is not a finite number"));
  EXPECT_TRUE(ReadFails(replace("k1", "-.inf"), 8, "k1", "'-.inf' is not a finite number"));
  EXPECT_TRUE(ReadFails(replace("k1", ""), 8, "k1", "has no value"));
  EXPECT_TRUE(ReadFails(replace("k1", "[0.1, 0.2]"), 8, "k1", "expected a single value"));
  EXPECT_TRUE(ReadFails(replace("fx_px", "3000 px"), 4, "fx_px", "'3000 px' is not a number"));
}

TEST(ReadCameraYaml, DocumentLevelErrors) {
  EXPECT_TRUE(ReadFails("", 0, "", "file is empty"));
  EXPECT_TRUE(ReadFails("# only a comment\n", 0, "", "file is empty"));
  EXPECT_TRUE(
      ReadFails("model: opencv\nwidth_px: [1, 2\nheight_px: 3\n", 3, "", "YAML syntax error"));
  EXPECT_TRUE(ReadFails("# c\n- model\n- opencv\n", 2, "", "expected a mapping of keys"));
  EXPECT_TRUE(ReadFails(kRequired + "---\nmodel: opencv\n", 9, "", "holds 2 YAML documents"));
}

CameraIntrinsics RandomCamera(std::mt19937* random) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  CameraIntrinsics camera;
  camera.width_px = 1000 + static_cast<int>(unit(*random) * 8000);
  camera.height_px = 1000 + static_cast<int>(unit(*random) * 6000);
  camera.fx_px = 500.0 + unit(*random) * 5000.0;
  camera.fy_px = camera.fx_px * (1.0 + 1e-3 * (unit(*random) - 0.5));
  camera.cx_px = camera.width_px * (0.4 + 0.2 * unit(*random));
  camera.cy_px = camera.height_px * (0.4 + 0.2 * unit(*random));
  camera.k1 = (unit(*random) - 0.5) * 0.4;
  camera.k2 = (unit(*random) - 0.5) * 0.1;
  camera.p1 = (unit(*random) - 0.5) * 1e-3;
  camera.p2 = (unit(*random) - 0.5) * 1e-7;
  camera.k3 = (unit(*random) - 0.5) * 1e-2;
  return camera;
}

TEST(WriteCameraYaml, RoundTripsExactly) {
  std::mt19937 random(3);
  for (int i = 0; i < 50; ++i) {
    const CameraIntrinsics camera = RandomCamera(&random);
    std::stringstream text;
    WriteCameraYaml(text, camera);
    ExpectSameCamera(ReadCameraYaml(text, kSource), camera);
  }
}

TEST(WriteCameraYaml, WritesCommentAndSigmasThatTheReaderIgnores) {
  std::mt19937 random(4);
  const CameraIntrinsics camera = RandomCamera(&random);
  CameraYamlWriteOptions options;
  options.comment = "calibration 2024-05-02\n\nsession A";
  options.sigma_by_key = {{"fx_px", 0.75}, {"k1", 2.5e-4}};
  std::stringstream text;
  WriteCameraYaml(text, camera, options);
  const std::string written = text.str();
  EXPECT_TRUE(written.starts_with("# calibration 2024-05-02\n#\n# session A\n")) << written;
  EXPECT_NE(written.find("\nmodel: opencv\n"), std::string::npos) << written;
  EXPECT_NE(written.find("  # sigma 0.75\n"), std::string::npos) << written;
  EXPECT_NE(written.find("\nk1: "), std::string::npos) << written;
  EXPECT_NE(written.find("  # sigma 0.00025\n"), std::string::npos) << written;
  ExpectSameCamera(ReadCameraYaml(text, kSource), camera);
}

TEST(WriteCameraYaml, RejectsCamerasAndSigmasThatWouldNotReadBack) {
  std::mt19937 random(5);
  const CameraIntrinsics good = RandomCamera(&random);
  std::ostringstream out;
  CameraIntrinsics camera = good;
  camera.width_px = 0;
  EXPECT_THROW(WriteCameraYaml(out, camera), std::invalid_argument);
  camera = good;
  camera.fy_px = -1.0;
  EXPECT_THROW(WriteCameraYaml(out, camera), std::invalid_argument);
  camera = good;
  camera.k2 = std::nan("");
  EXPECT_THROW(WriteCameraYaml(out, camera), std::invalid_argument);
  CameraYamlWriteOptions options;
  options.sigma_by_key = {{"focal", 1.0}};
  EXPECT_THROW(WriteCameraYaml(out, good, options), std::invalid_argument);
  options.sigma_by_key = {{"fx_px", -1.0}};
  EXPECT_THROW(WriteCameraYaml(out, good, options), std::invalid_argument);
}

}  // namespace
}  // namespace boresight
