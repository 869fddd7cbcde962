// `lkcalib import` of a colour camera's topics: a simulated colour capture written as a ROS1
// bag by Debian's python3-rosbag (tests/import/write_ros1_bag.py: the colour images in
// rgb8, bgr8 or mono8 with their CameraInfo) comes back as the dataset's colour stream,
// pixel for pixel, with the camera model of its CameraInfo; `extract --camera color`
// takes it. The same capture as an MCAP written by the MCAP project's own writer
// (tests/data/mcap/make_mcap_fixtures.mjs --color: bgr8 images in CDR) comes back the same.
#include <gtest/gtest.h>

#include "cli/import_test_fixture.h"
#include "lkcalib/io/png.h"

namespace import_test {
namespace {

class ImportColor : public lkcalib::CliTest {
 protected:
  static void SetUpTestSuite() {
    source_ =
        (fs::temp_directory_path() / ("lkcalib_import_color_" + std::to_string(getpid()))).string();
    fs::remove_all(source_);
    const std::string command = std::string(LKCALIB_BINARY) + " simulate --config " + kSource +
                                "/tests/data/color/sim.yaml --out " + source_ + " > /dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0);
  }
  static void TearDownTestSuite() { fs::remove_all(source_); }
  std::string WriteBag(const std::string& name, const std::string& options) {
    const std::string bag = Path(name);
    const std::string command = "/usr/bin/python3 " + kSource + "/tests/import/write_ros1_bag.py " +
                                source_ + " " + bag + " --frames 2 " + options;
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return bag;
  }
  static std::string source_;
};
std::string ImportColor::source_;

TEST_F(ImportColor, ColourTopicsComeBackPixelForPixelWithTheirCameraInfo) {
  if (!HavePythonRosbag()) GTEST_SKIP() << "python3-rosbag / python3-sensor-msgs absent";
  const Dataset source = lkcalib::ReadDataset(source_);
  const lkcalib::PinholeCamera& truth = source.Find(lkcalib::StreamKind::kColor)->camera;
  for (const std::string encoding : {"rgb8", "bgr8", "mono8"}) {
    SCOPED_TRACE(encoding);
    const std::string bag = WriteBag(encoding + ".bag", "--color-encoding " + encoding);
    const lkcalib::CommandRun run =
        Lkcalib("import --bag " + bag + " --depth-topic /camera/depth/image_raw --color-topic " +
                "/camera/rgb/image_raw --out " + Path(encoding));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("color /camera/rgb/image_raw (camera info /camera/rgb/camera_info)"),
              std::string::npos)
        << run.out;
    const Dataset imported = lkcalib::ReadDataset(Path(encoding));
    const lkcalib::DatasetStream* color = imported.Find(lkcalib::StreamKind::kColor);
    ASSERT_NE(color, nullptr);
    EXPECT_DOUBLE_EQ(color->camera.fx, truth.fx);
    EXPECT_DOUBLE_EQ(color->camera.cy, truth.cy);
    EXPECT_EQ(color->camera.distortion, lkcalib::LensDistortion::kBrownConrady);
    EXPECT_EQ(color->camera.coefficients, truth.coefficients);
    ASSERT_EQ(imported.poses.size(), 3u);
    for (size_t k = 0; k < 3; ++k) {
      const lkcalib::ColorImage a =
          lkcalib::ReadColorPng(source.Path(source.poses[k].File("color")));
      const lkcalib::ColorImage b =
          lkcalib::ReadColorPng(imported.Path(imported.poses[k].File("color")));
      ASSERT_EQ(a.rgb.size(), b.rgb.size());
      if (encoding == "mono8") {
        for (size_t i = 0; i < a.rgb.size(); i += 3) ASSERT_EQ(b.rgb[i + 1], a.rgb[i]) << i;
      } else {
        EXPECT_TRUE(a.rgb == b.rgb) << "pose " << k;
      }
    }
  }
  // The imported colour camera calibrates: its boards are found in every pose.
  const lkcalib::CommandRun extract =
      Lkcalib("extract --dataset " + Path("bgr8") + " --camera color --target " + source_ +
              "/target.yaml --out " + Path("corr.yaml"));
  EXPECT_EQ(extract.exit_code, 0) << extract.err;
  EXPECT_NE(extract.out.find("(3 of 3 poses, planes in the colour camera's frame)"),
            std::string::npos)
      << extract.out;
  // A colour topic that is not there is named with the recording's topics.
  const lkcalib::CommandRun missing =
      Lkcalib("import --bag " + Path("rgb8.bag") + " --depth-topic /camera/depth/image_raw " +
              "--color-topic /camera/color/image --out " + Path("missing"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("color topic /camera/color/image: no such topic"), std::string::npos)
      << missing.err;
}

TEST_F(ImportColor, AnMcapsColourTopicComesBackPixelForPixel) {
  const Dataset source = lkcalib::ReadDataset(source_);
  const lkcalib::CommandRun run =
      Lkcalib("import --mcap " + kSource + "/tests/data/mcap/capture_color.mcap" +
              " --depth-topic /camera/depth/image_raw --color-topic /camera/color/image_raw" +
              " --out " + Path("mcap"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("color /camera/color/image_raw (camera info /camera/color/camera_info)"),
            std::string::npos)
      << run.out;
  const Dataset imported = lkcalib::ReadDataset(Path("mcap"));
  const lkcalib::PinholeCamera& truth = source.Find(lkcalib::StreamKind::kColor)->camera;
  const lkcalib::DatasetStream* color = imported.Find(lkcalib::StreamKind::kColor);
  ASSERT_NE(color, nullptr);
  EXPECT_DOUBLE_EQ(color->camera.fx, truth.fx);
  EXPECT_DOUBLE_EQ(color->camera.cx, truth.cx);
  EXPECT_EQ(color->camera.coefficients, truth.coefficients);
  ASSERT_EQ(imported.poses.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    const lkcalib::ColorImage a = lkcalib::ReadColorPng(source.Path(source.poses[k].File("color")));
    const lkcalib::ColorImage b =
        lkcalib::ReadColorPng(imported.Path(imported.poses[k].File("color")));
    EXPECT_TRUE(a.rgb == b.rgb) << "pose " << k;
  }
}

}  // namespace
}  // namespace import_test
