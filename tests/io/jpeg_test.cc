// JPEG frames (io/jpeg.h) against OpenCV's decoder, which uses the same libjpeg: the same
// pixels, baseline and progressive, grey and colour; corrupt and truncated files refused.
#include "lkcalib/io/jpeg.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "testing/errors.h"
#include "testing/files.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;

cv::Mat Pattern(int channels) {
  cv::Mat image(37, 53, channels == 3 ? CV_8UC3 : CV_8UC1);
  for (int v = 0; v < image.rows; ++v)
    for (int u = 0; u < image.cols; ++u) {
      if (channels == 3)
        image.at<cv::Vec3b>(v, u) = cv::Vec3b(u * 4, v * 6, (u * v) % 256);
      else
        image.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>((u * 5 + v * 3) % 256);
    }
  return image;
}

TEST(Jpeg, DecodesAsOpenCvDoes) {
  for (int channels : {1, 3}) {
    for (int progressive : {0, 1}) {
      std::vector<std::uint8_t> bytes;
      ASSERT_TRUE(
          cv::imencode(".jpg", Pattern(channels), bytes,
                       {cv::IMWRITE_JPEG_QUALITY, 85, cv::IMWRITE_JPEG_PROGRESSIVE, progressive}));
      const std::string data(bytes.begin(), bytes.end());
      const ColorImage image = DecodeColorJpeg(data, "p.jpg");
      cv::Mat reference = cv::imdecode(bytes, cv::IMREAD_COLOR);  // BGR
      cv::cvtColor(reference, reference, cv::COLOR_BGR2RGB);
      ASSERT_EQ(image.width, 53);
      ASSERT_EQ(image.height, 37);
      EXPECT_EQ(JpegSize(data, "p.jpg"), (std::array<int, 2>{53, 37}));
      int worst = 0;
      for (size_t i = 0; i < image.rgb.size(); ++i)
        worst = std::max(worst, std::abs(int(image.rgb[i]) - int(reference.data[i])));
      EXPECT_EQ(worst, 0) << channels << " channels, progressive " << progressive;
    }
  }
}

TEST(Jpeg, CorruptAndTruncatedFilesAreRefused) {
  std::vector<std::uint8_t> bytes;
  ASSERT_TRUE(cv::imencode(".jpg", Pattern(3), bytes));
  const std::string data(bytes.begin(), bytes.end());
  EXPECT_NE(testing::InputErrorOf([&] {
              DecodeColorJpeg(data.substr(0, data.size() / 2), "t.jpg");
            }).find("t.jpg: JPEG: "),
            std::string::npos);
  EXPECT_NE(testing::InputErrorOf([&] {
              DecodeColorJpeg("\x89PNG....", "n.jpg");
            }).find("n.jpg: not a JPEG file"),
            std::string::npos);
  std::string corrupt = data;
  for (size_t i = corrupt.size() / 2; i < corrupt.size() / 2 + 40; ++i) corrupt[i] = '\xFF';
  EXPECT_NE(testing::InputErrorOf([&] { DecodeColorJpeg(corrupt, "c.jpg"); }).find("c.jpg: JPEG"),
            std::string::npos);
}

TEST(Jpeg, TheRealKinectColourFrame) {
  const fs::path file = fs::path(LKCALIB_SOURCE_DIR) / ".." / "shared" / "data" / "real" /
                        "kinect_herrera" / "0000-c1.jpg";
  if (!fs::exists(file)) GTEST_SKIP() << file << " is absent";
  const ColorImage image = ReadColorJpeg(file.string());
  EXPECT_EQ(image.width, 1280);
  EXPECT_EQ(image.height, 1024);
  cv::Mat reference = cv::imread(file.string(), cv::IMREAD_COLOR);
  cv::cvtColor(reference, reference, cv::COLOR_BGR2RGB);
  ASSERT_EQ(reference.total() * 3, image.rgb.size());
  EXPECT_EQ(0, std::memcmp(reference.data, image.rgb.data(), image.rgb.size()));
}

}  // namespace
}  // namespace lkcalib
