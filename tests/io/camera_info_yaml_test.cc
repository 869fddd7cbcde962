// camera_info YAML as ROS's camera_calibration writes it (camera_calibration_parsers'
// layout), into the camera model and back.
#include "lkcalib/io/camera_info_yaml.h"

#include <gtest/gtest.h>

#include "testing/errors.h"

namespace lkcalib {
namespace {

using testing::InputErrorOf;

// The layout camera_calibration_parsers' writeCalibrationYml emits (yaml-cpp, flow data).
const char kCalibrated[] = R"(image_width: 640
image_height: 480
camera_name: narrow_stereo
camera_matrix:
  rows: 3
  cols: 3
  data: [522.7053, 0, 315.6327, 0, 524.3145, 236.3814, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.1726, -0.3339, -0.0029, 0.0011, 0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [530.0508, 0, 316.2183, 0, 0, 533.8511, 235.5719, 0, 0, 0, 1, 0]
)";

TEST(CameraInfoYaml, ReadsWhatCameraCalibrationWrites) {
  const CameraInfoFile info = ParseCameraInfoYaml(kCalibrated, "head_camera.yaml");
  EXPECT_EQ(info.camera_name, "narrow_stereo");
  const PinholeCamera& c = info.camera;
  EXPECT_EQ(c.width, 640);
  EXPECT_EQ(c.height, 480);
  EXPECT_DOUBLE_EQ(c.fx, 522.7053);
  EXPECT_DOUBLE_EQ(c.fy, 524.3145);
  EXPECT_DOUBLE_EQ(c.cx, 315.6327);
  EXPECT_DOUBLE_EQ(c.cy, 236.3814);
  EXPECT_EQ(c.distortion, LensDistortion::kBrownConrady);
  EXPECT_DOUBLE_EQ(c.coefficients[0], 0.1726);
  EXPECT_DOUBLE_EQ(c.coefficients[3], 0.0011);
  EXPECT_DOUBLE_EQ(info.projection[0], 530.0508);  // kept as written (a rectified camera's)
}

TEST(CameraInfoYaml, WritesWhatItReadsAndTheReferenceReaderNeeds) {
  const PinholeCamera camera{848,
                             800,
                             286.1,
                             286.3,
                             421.4,
                             399.7,
                             LensDistortion::kEquidistant,
                             {-0.0104, 0.0478, -0.0455, 0.0088, 0.0}};
  const std::string text = FormatCameraInfoYaml("fisheye_left", camera);
  // Every key camera_calibration_parsers' reader requires, with its rows and cols.
  for (const char* key :
       {"image_width: 848\n", "image_height: 800\n", "camera_matrix:\n  rows: 3",
        "distortion_model: equidistant\n", "distortion_coefficients:\n  rows: 1\n  cols: 4",
        "rectification_matrix:\n  rows: 3", "projection_matrix:\n  rows: 3\n  cols: 4"}) {
    EXPECT_NE(text.find(key), std::string::npos) << key << "\n" << text;
  }
  const CameraInfoFile back = ParseCameraInfoYaml(text, "written");
  EXPECT_EQ(back.camera_name, "fisheye_left");
  EXPECT_EQ(back.camera.distortion, camera.distortion);
  EXPECT_EQ(back.camera.coefficients, camera.coefficients);
  EXPECT_EQ(back.camera.fx, camera.fx);
  EXPECT_EQ(back.camera.cy, camera.cy);
  EXPECT_EQ(FormatCameraInfoYaml("fisheye_left", back.camera), text);
}

// What the reference reader defaults, this one does: no distortion_model is plumb_bob, no
// camera_name is "unknown"; fewer plumb_bob coefficients leave the rest 0.
TEST(CameraInfoYaml, TakesTheReferenceReadersDefaults) {
  const CameraInfoFile info = ParseCameraInfoYaml(R"(image_width: 1280
image_height: 720
camera_matrix: {rows: 3, cols: 3, data: [900, 0, 640, 0, 900, 360, 0, 0, 1]}
distortion_coefficients: {rows: 1, cols: 4, data: [-0.1, 0.02, 0.001, 0.002]}
)",
                                                  "minimal.yaml");
  EXPECT_EQ(info.camera_name, "unknown");
  EXPECT_EQ(info.camera.distortion, LensDistortion::kBrownConrady);
  EXPECT_DOUBLE_EQ(info.camera.coefficients[3], 0.002);
  EXPECT_EQ(info.camera.coefficients[4], 0.0);
  EXPECT_DOUBLE_EQ(info.projection[2], 640.0);  // [K | 0]
}

TEST(CameraInfoYaml, WhatTheModelCannotHoldIsRefusedNamingTheField) {
  const std::string good = kCalibrated;
  auto edited = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  const struct {
    std::string text, expected;
  } cases[] = {
      {edited("distortion_model: plumb_bob", "distortion_model: rational_polynomial"),
       "c.yaml: distortion_model: expected plumb_bob, equidistant or none"},
      {edited("data: [0.1726, -0.3339, -0.0029, 0.0011, 0]",
              "data: [0.1726, -0.3339, -0.0029, 0.0011, 0, 0.1]"),
       "c.yaml: distortion_coefficients.data: expected a list of 5 finite numbers"},
      {edited("cols: 5\n  data: [0.1726, -0.3339, -0.0029, 0.0011, 0]",
              "cols: 6\n  data: [0.1726, -0.3339, -0.0029, 0.0011, 0, 0.1]"),
       "c.yaml: distortion_coefficients: expected at most 5 (k1 k2 p1 p2 k3) for plumb_bob, got 6"},
      {edited("data: [522.7053, 0, 315.6327", "data: [522.7053, 0.5, 315.6327"),
       "c.yaml: camera_matrix: expected no skew"},
      {edited("image_width: 640\n", ""), "c.yaml: image_width: missing key"},
      {edited("distortion_coefficients:", "distortion_coefficents:"),
       "c.yaml: distortion_coefficients: missing key"},
      {edited("camera_matrix:\n  rows: 3\n  cols: 3", "camera_matrix:\n  rows: 3\n  cols: 4"),
       "c.yaml: camera_matrix: expected 3 x 3, got 3 x 4"},
      {edited("image_height: 480", "image_height: -480"), "c.yaml: camera_matrix: width/height"},
  };
  for (const auto& c : cases) {
    const std::string error = InputErrorOf([&] { ParseCameraInfoYaml(c.text, "c.yaml"); });
    EXPECT_NE(error.find(c.expected), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace lkcalib
