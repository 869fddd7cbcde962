// lkcalib's PCD reader (import/pcd_scan.h) against PCL io's, the library it stands in for,
// on the real ACFR scans (PCD v0.7 ascii) and on the same points written by PCL io itself
// as binary and binary_compressed. Skips when ../shared/data/real/ is absent.
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <filesystem>

#include "lkcalib/import/pcd_scan.h"
#include "testing/files.h"

namespace {

namespace fs = std::filesystem;

std::vector<std::array<double, 2>> PclReturns(const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  std::vector<std::array<double, 2>> returns;
  for (const auto& p : cloud) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    if (p.x == 0.0F && p.y == 0.0F && p.z == 0.0F) continue;
    returns.push_back({p.x, p.y});
  }
  return returns;
}

TEST(PcdReader, GivesPclIoPointsOnTheAcfrScansInEveryEncoding) {
  const std::string folder =
      std::string(LKCALIB_SOURCE_DIR) + "/../shared/data/real/acfr_2d_lidar_camera/lasers";
  if (!fs::exists(folder)) GTEST_SKIP() << folder << " absent";
  const fs::path scratch = lkcalib::testing::FreshFolder("lkcalib_pcd");
  int files = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() != ".pcd") continue;
    ++files;
    pcl::PointCloud<pcl::PointXYZ> cloud;
    ASSERT_EQ(pcl::io::loadPCDFile(entry.path().string(), cloud), 0);
    const auto expected = PclReturns(cloud);
    EXPECT_GT(expected.size(), 300u);
    EXPECT_EQ(lkcalib::ReadPcdPoints(entry.path().string()), expected) << entry.path();
    const std::string binary = (scratch / "binary.pcd").string();
    const std::string compressed = (scratch / "compressed.pcd").string();
    ASSERT_EQ(pcl::io::savePCDFileBinary(binary, cloud), 0);
    ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(compressed, cloud), 0);
    EXPECT_EQ(lkcalib::ReadPcdPoints(binary), expected);
    EXPECT_EQ(lkcalib::ReadPcdPoints(compressed), expected);
  }
  EXPECT_EQ(files, 5);
  fs::remove_all(scratch);
}

}  // namespace
