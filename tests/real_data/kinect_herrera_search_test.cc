// The target search on a real Kinect v1 (../shared/data/real/kinect_herrera: Herrera et al.'s
// toolbox data, through the toolbox's own depth unit): on the 38 board frames, without an ROI
// and without a laser, at least 34 boards found within 2 deg and 2 cm of RANSAC inside the
// toolbox's hand-drawn polygons (the bar; results/real/kinect_herrera/ tables each
// frame). Skips when the shared folder is absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "lkcalib/import/kinect_toolbox_import.h"
#include "lkcalib/io/depth_unit_file.h"
#include "lkcalib/io/target.h"
#include "lkcalib/pipeline/extract_color.h"
#include "lkcalib/pipeline/extract_dataset.h"
#include "testing/files.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;

TEST(KinectHerreraSearch, FindsTheBoardOnRealFrames) {
  const fs::path data =
      fs::path(LKCALIB_SOURCE_DIR) / ".." / "shared" / "data" / "real" / "kinect_herrera";
  if (!fs::exists(data / "0000-d.pgm")) GTEST_SKIP() << data << " is absent";
  testing::TempFolder folder;
  KinectToolboxImportOptions import;
  import.folder = data.string();
  import.depth_unit = ReadDepthUnit((data / "full_set.yml").string());
  import.polygons = (data / "toolbox_depth_polygons.yaml").string();
  ImportKinectToolbox(import, folder.Path("dataset"));
  Dataset with_polygons = ReadDataset(folder.Path("dataset"));
  Dataset searched = with_polygons;
  for (DatasetPose& pose : searched.poses) pose.roi.reset();
  ExtractionOptions options;
  const ExtractionResult reference = ExtractDataset(with_polygons, options);
  options.target_size = std::array<double, 2>{0.92, 0.56};  // experiments/real/kinect_herrera
  const ExtractionResult found = ExtractDataset(searched, options);
  std::map<int, Plane> polygon_planes;
  for (const PoseObservation& pose : reference.correspondences.poses)
    polygon_planes[pose.id] = pose.plane_in_camera;
  int within = 0;
  for (const PoseObservation& pose : found.correspondences.poses) {
    if (pose.id > 37 || !polygon_planes.count(pose.id)) continue;
    const Plane& a = pose.plane_in_camera;
    const Plane& b = polygon_planes[pose.id];
    const double angle = std::acos(std::min(1.0, a.normal.dot(b.normal))) * 180 / 3.14159265358979;
    const bool ok = angle <= 2.0 && std::abs(a.distance - b.distance) <= 0.02;
    within += ok;
    if (!ok)
      std::printf("frame %d: %.2f deg, %.1f mm off\n", pose.id, angle,
                  1000 * std::abs(a.distance - b.distance));
  }
  EXPECT_GE(within, 34);

  // The colour camera's planes alone (no laser), with the toolbox's intrinsics, on five of
  // the 38 colour frames (near, far, turned): each gives its board's plane.
  ColorExtractionOptions color;
  color.intrinsics = ReadKinectToolboxYaml((data / "full_set.yml").string()).color;
  Dataset some = with_polygons;
  some.poses.erase(std::remove_if(some.poses.begin(), some.poses.end(),
                                  [](const DatasetPose& pose) { return pose.id % 9 != 1; }),
                   some.poses.end());  // 1, 10, 19, 28, 37
  const ColorExtractionResult planes = ExtractColorDataset(
      some,
      ReadTarget(std::string(LKCALIB_SOURCE_DIR) + "/experiments/real/kinect_herrera/target.yaml"),
      color);
  EXPECT_EQ(planes.correspondences.poses.size(), 5u);
  for (const PoseObservation& pose : planes.correspondences.poses) {
    EXPECT_TRUE(pose.points_in_laser.empty());
    EXPECT_TRUE(pose.plane_covariance);
  }
}

}  // namespace
}  // namespace lkcalib
