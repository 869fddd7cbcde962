// The colour camera's ROS messages (import/color_messages.h): every encoding into RGB with
// row padding, CameraInfo's models into the camera model, and what is refused.
#include "lkcalib/import/color_messages.h"

#include <gtest/gtest.h>

#include "testing/errors.h"

namespace lkcalib {
namespace {

ImageMessage TwoPixels(const std::string& encoding, std::vector<std::uint8_t> row, int step) {
  ImageMessage image;
  image.width = 2, image.height = 2, image.encoding = encoding;
  image.step = static_cast<std::uint32_t>(step);
  for (int r = 0; r < 2; ++r) {
    image.data.insert(image.data.end(), row.begin(), row.end());
    image.data.resize(static_cast<size_t>((r + 1) * step), 0xEE);  // row padding
  }
  return image;
}

TEST(ColorMessages, EveryEncodingComesBackAsRgb) {
  const std::vector<std::uint8_t> expected = {10, 20, 30, 40, 50, 60};
  const struct {
    const char* encoding;
    std::vector<std::uint8_t> row;
    int step;
  } cases[] = {{"rgb8", {10, 20, 30, 40, 50, 60}, 8},
               {"bgr8", {30, 20, 10, 60, 50, 40}, 6},
               {"rgba8", {10, 20, 30, 255, 40, 50, 60, 255}, 8},
               {"bgra8", {30, 20, 10, 255, 60, 50, 40, 255}, 9}};
  for (const auto& c : cases) {
    const ColorImage image = ToColorImage(TwoPixels(c.encoding, c.row, c.step), "m");
    ASSERT_EQ(image.rgb.size(), 12u) << c.encoding;
    EXPECT_EQ(std::vector<std::uint8_t>(image.rgb.begin() + 6, image.rgb.end()), expected)
        << c.encoding;
  }
  ImageMessage mono16 = TwoPixels("mono16", {0x34, 0x12, 0x78, 0x56}, 4);  // little-endian
  EXPECT_EQ(ToColorImage(mono16, "m").rgb[3], 0x56);
  mono16.is_bigendian = 1;
  EXPECT_EQ(ToColorImage(mono16, "m").rgb[3], 0x78);
  EXPECT_NE(testing::InputErrorOf([] {
              ToColorImage(TwoPixels("yuv422", {1, 2, 3, 4}, 4), "msg 3");
            }).find("msg 3: encoding: expected rgb8"),
            std::string::npos);
  EXPECT_NE(testing::InputErrorOf([] {
              ToColorImage(TwoPixels("rgb8", {1, 2, 3}, 3), "msg 4");
            }).find("msg 4: width, height, step, data"),
            std::string::npos);
}

TEST(ColorMessages, CameraInfoIntoTheCameraModel) {
  CameraInfoMessage info;
  info.width = 640, info.height = 480;
  info.k = {520, 0, 320, 0, 521, 240, 0, 0, 1};
  info.distortion_model = "plumb_bob";
  info.d = {0.1, -0.2, 0.001, 0.002, 0.05};
  PinholeCamera camera = ToPinholeCamera(info, "m");
  EXPECT_EQ(camera.distortion, LensDistortion::kBrownConrady);
  EXPECT_DOUBLE_EQ(camera.coefficients[4], 0.05);
  info.d = {0, 0, 0, 0, 0};
  EXPECT_EQ(ToPinholeCamera(info, "m").distortion, LensDistortion::kNone);
  info.distortion_model = "equidistant";
  info.d = {0.01, 0.02, 0.0, 0.0};
  EXPECT_EQ(ToPinholeCamera(info, "m").distortion, LensDistortion::kEquidistant);
  info.distortion_model = "rational_polynomial";
  info.d.assign(8, 0.01);
  EXPECT_NE(testing::InputErrorOf([&] {
              ToPinholeCamera(info, "msg 7");
            }).find("msg 7: distortion_model, D: expected plumb_bob"),
            std::string::npos);
  info.distortion_model = "plumb_bob";
  info.d = {};
  info.k = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_NE(
      testing::InputErrorOf([&] { ToPinholeCamera(info, "msg 8"); }).find("camera-intrinsics"),
      std::string::npos);
}

}  // namespace
}  // namespace lkcalib
