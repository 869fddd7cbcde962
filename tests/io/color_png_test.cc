// Colour PNGs as 8-bit RGB, against OpenCV's imread (its PNG decoder is libpng's too, with
// the same conversions): files OpenCV writes in every colour type it writes, and the real
// ACFR camera frames when ../shared is there.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "lkcalib/common/error.h"
#include "lkcalib/io/png.h"
#include "testing/files.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;

// `path` decoded by OpenCV as 8-bit colour, RGB order.
cv::Mat OpenCvRgb(const std::string& path) {
  cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

void ExpectSameAsOpenCv(const std::string& path) {
  const ColorImage image = ReadColorPng(path);
  const cv::Mat expected = OpenCvRgb(path);
  ASSERT_EQ(image.width, expected.cols) << path;
  ASSERT_EQ(image.height, expected.rows) << path;
  ASSERT_TRUE(expected.isContinuous());
  EXPECT_TRUE(std::equal(image.rgb.begin(), image.rgb.end(), expected.data)) << path;
  cv::Mat grey;
  cv::cvtColor(expected, grey, cv::COLOR_RGB2GRAY);
  const std::vector<std::uint8_t> ours = image.Grey();
  int worst = 0;
  for (size_t i = 0; i < ours.size(); ++i)
    worst = std::max(worst, std::abs(ours[i] - grey.data[i]));
  EXPECT_LE(worst, 1) << path << ": grey";  // the same weights; OpenCV rounds its own way
}

TEST(ColorPng, EveryColourTypeOpenCvWritesReadsAsOpenCvReadsIt) {
  const testing::TempFolder folder("lkcalib_color_png");
  std::mt19937 generator(3);
  std::uniform_int_distribution<int> value(0, 65535);
  auto random_image = [&](int type) {
    cv::Mat image(37, 53, type);
    for (int v = 0; v < image.rows; ++v) {
      for (int u = 0; u < image.cols * image.channels(); ++u) {
        if (image.depth() == CV_16U) {
          image.ptr<std::uint16_t>(v)[u] = static_cast<std::uint16_t>(value(generator));
        } else {
          image.ptr<std::uint8_t>(v)[u] = static_cast<std::uint8_t>(value(generator) >> 8);
        }
      }
    }
    return image;
  };
  const struct {
    const char* name;
    int type;
  } kinds[] = {{"grey8", CV_8UC1},  {"grey16", CV_16UC1}, {"bgr8", CV_8UC3},
               {"bgr16", CV_16UC3}, {"bgra8", CV_8UC4},   {"bgra16", CV_16UC4}};
  for (const auto& kind : kinds) {
    const std::string path = folder.Path(std::string(kind.name) + ".png");
    ASSERT_TRUE(cv::imwrite(path, random_image(kind.type))) << kind.name;
    ExpectSameAsOpenCv(path);
  }
  std::ofstream(folder.Path("not.png")) << "GIF89a";
  EXPECT_THROW(ReadColorPng(folder.Path("not.png")), InputError);
}

TEST(ColorPng, TheRealAcfrFramesReadAsOpenCvReadsThem) {
  const fs::path folder =
      fs::path(LKCALIB_SOURCE_DIR) / "../shared/data/real/acfr_2d_lidar_camera/images";
  if (!fs::exists(folder)) GTEST_SKIP() << folder << " absent";
  int frames = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() != ".png") continue;
    ExpectSameAsOpenCv(entry.path().string());
    ++frames;
  }
  EXPECT_GE(frames, 5);
}

}  // namespace
}  // namespace lkcalib
