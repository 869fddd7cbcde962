// The dataset manifest: lkcalib-dataset/2 streams keyed by sensor name, and version 1
// manifests (fixed depth and laser fields) as the code before streams wrote them.
#include "lkcalib/io/dataset.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "testing/errors.h"
#include "testing/files.h"

namespace lkcalib {
namespace {

using testing::InputErrorOf;
using testing::TempFolder;

// `lkcalib simulate` of experiments/sim/paper_modified.yaml with 5 poses and the raw
// disparity, written by the lkcalib-dataset/1 writer (before streams; the fuzz seed of
// the same name).
const std::string kVersion1 =
    std::string(LKCALIB_SOURCE_DIR) + "/tests/data/datasets/simulated_v1.dataset.yaml";

Dataset ReadManifest(const TempFolder& folder, const std::string& text) {
  std::ofstream(folder.Path("dataset.yaml")) << text;
  return ReadDataset(folder.path().string());
}

TEST(Dataset, AVersion1ManifestReadsAsTheStreamsDepthAndLaser) {
  const TempFolder folder("lkcalib_dataset");
  const Dataset dataset = ReadManifest(folder, testing::Slurp(kVersion1));
  ASSERT_EQ(dataset.streams.size(), 2u);
  EXPECT_EQ(dataset.Depth().name, "depth");
  EXPECT_EQ(dataset.Laser().name, "laser");
  EXPECT_DOUBLE_EQ(dataset.Depth().depth.fx, 575.8157);
  EXPECT_DOUBLE_EQ(dataset.Depth().depth.depth_scale, 0.001);
  EXPECT_DOUBLE_EQ(dataset.Depth().depth.raw_offset, 1090);
  EXPECT_EQ(dataset.Laser().laser.beams, 682);
  ASSERT_EQ(dataset.poses.size(), 5u);
  for (const DatasetPose& pose : dataset.poses) {
    char stem[8];
    std::snprintf(stem, sizeof(stem), "%03d", pose.id);
    EXPECT_EQ(dataset.DepthFile(pose), std::string("depth/") + stem + ".png");
    EXPECT_EQ(dataset.LaserFile(pose), std::string("laser/") + stem + ".csv");
    EXPECT_EQ(pose.raw.at("depth"), std::string("depth/") + stem + "_raw.png");
    ASSERT_TRUE(pose.roi && pose.roi->box);
    ASSERT_TRUE(pose.ground_truth.has_value());
    EXPECT_NEAR(pose.ground_truth->plane_in_depth.normal.norm(), 1.0, 1e-12);
  }
  EXPECT_EQ(*dataset.poses[0].roi->box, (std::array<int, 4>{59, 79, 467, 479}));
  ASSERT_TRUE(dataset.depth_from_laser.has_value());
}

// What version 1 said, version 2 says: the manifest written from a version 1 read reads
// back to the same dataset, and writing it again gives the same bytes.
TEST(Dataset, Version2KeepsEverythingVersion1Said) {
  const TempFolder folder("lkcalib_dataset");
  const Dataset from_v1 = ReadManifest(folder, testing::Slurp(kVersion1));
  const std::string v2 = FormatManifest(from_v1);
  EXPECT_EQ(v2.rfind("format: lkcalib-dataset/2\n", 0), 0u) << v2;
  EXPECT_NE(v2.find("\nstreams:\n  depth: {kind: depth, width: 640"), std::string::npos) << v2;
  EXPECT_NE(v2.find("    files: {depth: depth/000.png, laser: laser/000.csv}\n    raw: {depth: "
                    "depth/000_raw.png}\n"),
            std::string::npos)
      << v2;
  const Dataset from_v2 = ReadManifest(folder, v2);
  EXPECT_EQ(FormatManifest(from_v2), v2);
  ASSERT_EQ(from_v2.poses.size(), from_v1.poses.size());
  for (size_t j = 0; j < from_v1.poses.size(); ++j) {
    EXPECT_EQ(from_v2.poses[j].files, from_v1.poses[j].files);
    EXPECT_EQ(from_v2.poses[j].raw, from_v1.poses[j].raw);
    EXPECT_EQ(from_v2.poses[j].ground_truth->laser_beams,
              from_v1.poses[j].ground_truth->laser_beams);
  }
}

TEST(Dataset, AColourStreamKeepsItsDistortion) {
  const TempFolder folder("lkcalib_dataset");
  const Dataset dataset = ReadManifest(folder, R"(format: lkcalib-dataset/2
streams:
  rgb: {kind: color, width: 1280, height: 960, fx: 1044.2, fy: 1043.9, cx: 640.1, cy: 479.6,
        distortion: plumb_bob, coefficients: [-0.21, 0.15, 0.001, -0.0004, -0.05]}
  scanner: {kind: laser, angle_min: -2.35, angle_increment: 0.0043633, beams: 1081,
            range_min: 0.02, range_max: 30}
poses:
  - id: 0
    files: {rgb: color/000.png, scanner: laser/000.csv}
)");
  const DatasetStream* rgb = dataset.Find(StreamKind::kColor);
  ASSERT_NE(rgb, nullptr);
  EXPECT_EQ(rgb->name, "rgb");
  EXPECT_EQ(rgb->camera.distortion, LensDistortion::kBrownConrady);
  EXPECT_DOUBLE_EQ(rgb->camera.coefficients[4], -0.05);
  EXPECT_EQ(dataset.Find(StreamKind::kDepth), nullptr);
  EXPECT_EQ(dataset.LaserFile(dataset.poses[0]), "laser/000.csv");
  EXPECT_EQ(dataset.DepthFile(dataset.poses[0]), "");
  EXPECT_NE(InputErrorOf([&] { dataset.Depth(); }).find("expected a depth stream"),
            std::string::npos);
  const Dataset again = ReadManifest(folder, FormatManifest(dataset));
  EXPECT_EQ(again.Find(StreamKind::kColor)->camera.coefficients, rgb->camera.coefficients);
  EXPECT_EQ(FormatManifest(again), FormatManifest(dataset));
}

TEST(Dataset, AColourStreamMayComeWithoutIntrinsics) {
  const TempFolder folder("lkcalib_dataset");
  const Dataset dataset = ReadManifest(folder, R"(format: lkcalib-dataset/2
streams:
  camera: {kind: color, width: 640, height: 480}
poses:
  - id: 0
    files: {camera: color/000.png}
)");
  const DatasetStream* camera = dataset.Find(StreamKind::kColor);
  ASSERT_NE(camera, nullptr);
  EXPECT_FALSE(camera->intrinsics_known);
  EXPECT_EQ(camera->camera.width, 640);
  const std::string manifest = FormatManifest(dataset);
  EXPECT_NE(manifest.find("camera: {kind: color, width: 640, height: 480}"), std::string::npos)
      << manifest;
  EXPECT_FALSE(ReadManifest(folder, manifest).Find(StreamKind::kColor)->intrinsics_known);
}

// Each bad manifest is an InputError naming the file and the field.
TEST(Dataset, BadStreamsAreRefusedNamingTheField) {
  const TempFolder folder("lkcalib_dataset");
  const std::string head = "format: lkcalib-dataset/2\nstreams:\n";
  const std::string laser =
      "  urg: {kind: laser, angle_min: -2, angle_increment: 0.006, beams: 600, range_min: 0.02, "
      "range_max: 5.6}\n";
  const std::string depth =
      "  kinect: {kind: depth, width: 640, height: 480, fx: 575, fy: 575, cx: 320, cy: 240, "
      "depth_scale: 0.001}\n";
  const std::string pose = "poses:\n  - id: 0\n    files: {urg: laser/000.csv}\n";
  const struct {
    std::string manifest, expected;
  } cases[] = {
      {head + laser +
           "  sick: {kind: laser, angle_min: -2, angle_increment: 0.006, beams: 600, "
           "range_min: 0.02, range_max: 5.6}\n" +
           pose,
       "streams.sick: expected at most one stream of kind laser, 'urg' is one already"},
      {head + "  urg: {kind: radar}\n" + pose, "streams.urg.kind: expected depth, laser or color"},
      {head +
           "  urg: {kind: laser, angle_mn: -2, angle_increment: 0.006, beams: 600, range_min: "
           "0.02, range_max: 5.6}\n" +
           pose,
       "streams.urg.angle_mn: unknown key"},
      {head + "  urg: {kind: laser, angle_min: -2, angle_increment: 0.006, range_min: 0.02}\n" +
           pose,
       "streams.urg.beams: missing key 'beams'"},
      {head + laser + "poses:\n  - id: 0\n    files: {lidar: laser/000.csv}\n",
       "pose 0: files.lidar: expected the name of one of the streams"},
      {head + laser +
           "  rgb: {kind: color, width: 640, height: 480, fx: 500, fy: 500, cx: 320, cy: 240}\n" +
           pose + "    raw: {rgb: rgb/000_raw.png}\n",
       "pose 0: raw.rgb: expected a depth stream (its raw disparity) or a laser stream"},
      {head + laser + "poses:\n  - id: 0\n", "pose 0: files: expected the file of at least one"},
      {head + laser + pose + "    roi: {box: [0, 0, 10, 10]}\n",
       "pose 0: roi: expected a depth stream"},
      {"format: lkcalib-dataset/3\nstreams:\n" + laser + pose,
       "format: expected 'lkcalib-dataset/2' (or 'lkcalib-dataset/1')"},
      {head +
           "  rgb: {kind: color, width: 640, height: 480, fx: 500, fy: 500, cx: 320, cy: "
           "240, distortion: fisheye}\n" +
           pose,
       "streams.rgb.distortion: expected none, plumb_bob or equidistant"},
      {head + "  rgb: {kind: color, width: 640, height: 480, fx: 500}\n" + pose,
       "streams.rgb.fy: missing key 'fy'"},
      {head + "  rgb: {kind: color, width: 640, height: 480, distortion: plumb_bob}\n" + pose,
       "streams.rgb.distortion: expected fx, fy, cx and cy with a distortion model"},
  };
  for (const auto& c : cases) {
    const std::string error = InputErrorOf([&] { ReadManifest(folder, c.manifest); });
    EXPECT_NE(error.find(folder.Path("dataset.yaml") + ": "), std::string::npos) << error;
    EXPECT_NE(error.find(c.expected), std::string::npos) << error << "\n" << c.manifest;
  }
}

}  // namespace
}  // namespace lkcalib
