// `lkcalib import --kinect-toolbox` (import/kinect_toolbox_import.h): a folder in the
// toolbox's layout, PGMs written as netpbm describes them (with a header comment, both
// maxvals) and JPEGs written by OpenCV, into a dataset; every refusal leaves nothing; the
// real unit's 46 frames when ../shared is there.
#include "lkcalib/import/kinect_toolbox_import.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "lkcalib/io/dataset.h"
#include "lkcalib/io/depth_unit_file.h"
#include "lkcalib/io/png.h"
#include "testing/errors.h"
#include "testing/files.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;
using testing::InputErrorOf;
using testing::TempFolder;

std::string Pgm(int width, int height, int maxval, int value, const char* magic = "P5") {
  std::string bytes = std::string(magic) + "\n# written by the test\n" + std::to_string(width) +
                      " " + std::to_string(height) + "\n" + std::to_string(maxval) + "\n";
  for (int i = 0; i < width * height; ++i) {
    const int v = i == 0 ? 2047 : value;
    bytes += static_cast<char>(v >> 8);
    bytes += static_cast<char>(v & 0xFF);
  }
  return bytes;
}

void Write(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

void Jpeg(const std::string& path, int width, int height) {
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(30, 120, 220));
  ASSERT_TRUE(cv::imwrite(path, image));
}

TEST(KinectToolboxImport, ImportsRawAndColour) {
  TempFolder folder;
  const fs::path in = folder.path() / "in";
  fs::create_directories(in);
  Write((in / "0000-d.pgm").string(), Pgm(640, 480, 2048, 900));
  Jpeg((in / "0000-c1.jpg").string(), 1280, 1024);
  Write((in / "0002-d.pgm").string(), Pgm(640, 480, 2047, 700));  // a pose of depth alone
  Jpeg((in / "0003-c1.jpg").string(), 1280, 1024);                // and of colour alone
  Write((in / "notes.txt").string(), "ignored");
  Write((in / "polygons.yaml").string(), "0000-d.pgm: [[10, 10], [600, 12], [590, 400]]\n");
  KinectToolboxImportOptions options;
  options.folder = in.string();
  options.polygons = (in / "polygons.yaml").string();
  const KinectToolboxImport result = ImportKinectToolbox(options, folder.Path("out"));
  EXPECT_NE(result.note.find("nominal Kinect"), std::string::npos);
  const Dataset dataset = ReadDataset(folder.Path("out"));
  ASSERT_EQ(dataset.poses.size(), 3u);
  EXPECT_EQ(dataset.poses[1].id, 2);
  EXPECT_EQ(dataset.poses[2].id, 3);
  const DatasetStream* color = dataset.Find(StreamKind::kColor);
  ASSERT_TRUE(color);
  EXPECT_EQ(color->camera.width, 1280);
  EXPECT_EQ(color->camera.height, 1024);
  EXPECT_FALSE(color->intrinsics_known);
  EXPECT_FALSE(dataset.Find(StreamKind::kLaser));
  const DatasetStream& depth = dataset.Depth();
  EXPECT_EQ(depth.depth_unit, "depth_unit.yaml");
  const DepthUnit unit = ReadDepthUnit(dataset.Path(depth.depth_unit));
  ASSERT_TRUE(dataset.poses[0].roi);
  EXPECT_EQ(dataset.poses[0].roi->polygon.size(), 3u);
  EXPECT_FALSE(dataset.poses[1].roi);
  // The raw frame kept as it was, the depth converted through the unit.
  const GrayImage raw = ReadGrayPng(dataset.Path(dataset.poses[1].raw.at("depth")));
  EXPECT_EQ(raw.values[0], 2047);
  EXPECT_EQ(raw.values[1], 700);
  const DepthImage stored =
      ReadDepthPng(dataset.Path(dataset.poses[1].files.at("depth")), depth.depth);
  EXPECT_EQ(stored.values[0], 0);
  EXPECT_EQ(stored.values[1], static_cast<std::uint16_t>(std::round(unit.Depth(1, 0, 700) * 1000)));
  EXPECT_NEAR(unit.Depth(1, 0, 700), 8 * 575.8157 * 0.075 / (1090 - 700), 1e-12);
}

TEST(KinectToolboxImport, BadFramesAreRefusedAndNothingIsWritten) {
  struct Case {
    std::string name, bytes, expected;
  };
  const std::string good = Pgm(640, 480, 2048, 900);
  const std::vector<Case> cases = {
      {"0001-d.pgm", Pgm(640, 480, 2048, 900, "P2"), "0001-d.pgm: PGM header: expected P5"},
      {"0001-d.pgm", Pgm(320, 240, 2048, 900), "PGM size: expected 640 x 480"},
      {"0001-d.pgm", Pgm(640, 480, 4095, 900), "PGM maxval: expected 2047 or 2048"},
      {"0001-d.pgm", good.substr(0, good.size() - 7), "PGM raster: expected 614400 bytes"},
      {"0001-d.pgm", Pgm(640, 480, 2048, 3000), "expected an 11-bit value"},
  };
  for (const Case& c : cases) {
    TempFolder folder;
    const fs::path in = folder.path() / "in";
    fs::create_directories(in);
    Write((in / "0000-d.pgm").string(), good);
    Write((in / c.name).string(), c.bytes);
    KinectToolboxImportOptions options;
    options.folder = in.string();
    const std::string message =
        InputErrorOf([&] { ImportKinectToolbox(options, folder.Path("out")); });
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos);
    EXPECT_FALSE(fs::exists(folder.Path("out"))) << c.expected;
  }
  TempFolder folder;
  const fs::path in = folder.path() / "in";
  fs::create_directories(in);
  Jpeg((in / "0000-c1.jpg").string(), 1280, 1024);
  Jpeg((in / "0001-c1.jpg").string(), 640, 480);
  KinectToolboxImportOptions options;
  options.folder = in.string();
  const std::string message =
      InputErrorOf([&] { ImportKinectToolbox(options, folder.Path("out")); });
  EXPECT_NE(message.find("0001-c1.jpg: image size 640 x 480: expected 1280 x 1024"),
            std::string::npos)
      << message;
  EXPECT_FALSE(fs::exists(folder.Path("out")));
}

TEST(KinectToolboxImport, TheRealUnit) {
  const fs::path data =
      fs::path(LKCALIB_SOURCE_DIR) / ".." / "shared" / "data" / "real" / "kinect_herrera";
  if (!fs::exists(data / "0000-d.pgm")) GTEST_SKIP() << data << " is absent";
  TempFolder folder;
  KinectToolboxImportOptions options;
  options.folder = data.string();
  options.depth_unit = ReadDepthUnit((data / "full_set.yml").string());
  options.polygons = (data / "toolbox_depth_polygons.yaml").string();
  ImportKinectToolbox(options, folder.Path("out"));
  const Dataset dataset = ReadDataset(folder.Path("out"));
  ASSERT_EQ(dataset.poses.size(), 46u);
  int colour = 0, rois = 0;
  for (const DatasetPose& pose : dataset.poses) {
    colour += pose.Has("color");
    rois += pose.roi ? 1 : 0;
  }
  EXPECT_EQ(colour, 38);
  EXPECT_GE(rois, 30);
  EXPECT_EQ(dataset.Depth().depth.distortion, LensDistortion::kBrownConrady);
  EXPECT_EQ(dataset.Find(StreamKind::kColor)->camera.width, 1280);
}

}  // namespace
}  // namespace lkcalib
