// The fixture of the `lkcalib import` tests (import_command_test.cc,
// import_bag_quirks_test.cc): a simulated capture made once for the suite, bags of it
// written by Debian's python3-rosbag (tests/import/write_ros1_bag.py), and the comparison
// of an imported dataset with that capture.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/cli_test_fixture.h"
#include "lkcalib/io/dataset.h"

namespace import_test {

namespace fs = std::filesystem;
using lkcalib::CommandRun;
using lkcalib::Dataset;

inline const std::string kSource = LKCALIB_SOURCE_DIR;
inline const std::string kReal = kSource + "/../shared/data/real/";

inline bool HavePythonRosbag() {
  return std::system("/usr/bin/python3 -c 'import rosbag, sensor_msgs.msg, PIL' 2>/dev/null") == 0;
}

// The imported dataset holds the source's first `poses` poses: depth exactly, every range
// within float precision (the messages carry float32), the same valid beams.
inline void ExpectSameCapture(const std::string& source_folder, const std::string& imported_folder,
                              const std::vector<int>& source_poses) {
  const Dataset source = lkcalib::ReadDataset(source_folder);
  const Dataset imported = lkcalib::ReadDataset(imported_folder);
  ASSERT_EQ(imported.poses.size(), source_poses.size());
  EXPECT_EQ(imported.Depth().depth.width, source.Depth().depth.width);
  EXPECT_DOUBLE_EQ(imported.Depth().depth.fx, source.Depth().depth.fx);
  EXPECT_DOUBLE_EQ(imported.Depth().depth.cy, source.Depth().depth.cy);
  EXPECT_EQ(imported.Laser().laser.beams, source.Laser().laser.beams);
  EXPECT_NEAR(imported.Laser().laser.angle_increment, source.Laser().laser.angle_increment, 1e-9);
  for (size_t k = 0; k < source_poses.size(); ++k) {
    SCOPED_TRACE("pose " + std::to_string(k));
    const lkcalib::DatasetPose& from = source.poses[source_poses[k]];
    const lkcalib::DatasetPose& to = imported.poses[k];
    const auto a = lkcalib::ReadDepthPng(source.Path(from.File("depth")), source.Depth().depth);
    const auto b = lkcalib::ReadDepthPng(imported.Path(to.File("depth")), imported.Depth().depth);
    EXPECT_TRUE(a.values == b.values) << "depth differs";
    const auto la = lkcalib::ReadLaserCsv(source.Path(from.File("laser")), source.Laser().laser);
    const auto lb = lkcalib::ReadLaserCsv(imported.Path(to.File("laser")), imported.Laser().laser);
    ASSERT_EQ(la.ranges.size(), lb.ranges.size());
    int valid = 0;
    for (size_t i = 0; i < la.ranges.size(); ++i) {
      ASSERT_EQ(la.ranges[i].has_value(), lb.ranges[i].has_value()) << "beam " << i;
      if (!la.ranges[i]) continue;
      ++valid;
      EXPECT_NEAR(*lb.ranges[i], *la.ranges[i], 6e-8 * *la.ranges[i] + 1e-12) << "beam " << i;
    }
    EXPECT_GT(valid, 100);
  }
}

class ImportCommand : public lkcalib::CliTest {
 protected:
  static void SetUpTestSuite() {
    // The capture the MCAP fixtures were made from (the simulator is deterministic).
    source_ = (fs::temp_directory_path() / ("lkcalib_import_source_" + std::to_string(getpid())))
                  .string();
    fs::remove_all(source_);
    const std::string command = std::string(LKCALIB_BINARY) + " simulate --config " + kSource +
                                "/tests/data/mcap/sim.yaml --out " + source_ + " > /dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0);
  }
  static void TearDownTestSuite() { fs::remove_all(source_); }

  std::string WriteBag(const std::string& name, const std::string& options) {
    const std::string bag = Path(name);
    const std::string command = "/usr/bin/python3 " + kSource + "/tests/import/write_ros1_bag.py " +
                                source_ + " " + bag + " " + options;
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return bag;
  }

  inline static std::string source_;
};

}  // namespace import_test
