// ROS 1 bags as rosbag reads them (import/ros1_bag_check.h, its list of writers' quirks):
// bags that rosbag reads are imported, or refused for what they hold, never for their
// structure. Written by Debian's python3-rosbag, then, for the early-rosbag index records,
// patched the way rosbag of 2010 wrote them. And recordings of one device: laser-only and
// depth-only imports, every scan kept, and `laser-noise` on the real URG-04LX recording
// (../shared, skipped when absent).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>

#include "cli/import_test_fixture.h"
#include "lkcalib/io/dataset_files.h"
#include "testing/files.h"

namespace {

using import_test::ExpectSameCapture;
using import_test::HavePythonRosbag;
using import_test::ImportCommand;
using import_test::kReal;
using lkcalib::CommandRun;
namespace fs = std::filesystem;

std::uint32_t U32(const std::string& bytes, size_t at) {
  std::uint32_t value = 0;
  std::memcpy(&value, bytes.data() + at, 4);
  return value;
}

// Every index record (op 4) of the bag gets data_len = 20 x count, as rosbag of 2010 wrote
// it; the rest of the file is unchanged. Records are walked as rosbag lays them out.
int PatchIndexRecordsAsEarlyRosbag(const std::string& path) {
  std::string bag = lkcalib::testing::Slurp(path);
  int patched = 0;
  for (size_t at = 13; at + 8 <= bag.size();) {
    const std::uint32_t header_len = U32(bag, at);
    const size_t header = at + 4, data_len_at = header + header_len;
    std::uint8_t op = 0;
    std::uint32_t count = 0;
    for (size_t f = header; f < data_len_at;) {
      const std::uint32_t field_len = U32(bag, f);
      const std::string field = bag.substr(f + 4, field_len);
      if (field.rfind("op=", 0) == 0) op = static_cast<std::uint8_t>(field[3]);
      if (field.rfind("count=", 0) == 0) std::memcpy(&count, field.data() + 6, 4);
      f += 4 + field_len;
    }
    std::uint32_t data_len = U32(bag, data_len_at);
    if (op == 4) {
      data_len = 12 * count;  // what follows; the field is written as 20 x count
      const std::uint32_t early = 20 * count;
      std::memcpy(&bag[data_len_at], &early, 4);
      ++patched;
    }
    at = data_len_at + 4 + data_len;
  }
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bag;
  return patched;
}

TEST_F(ImportCommand, EarlyRosbagIndexRecordsImportAsTheSameCapture) {
  if (!HavePythonRosbag()) GTEST_SKIP() << "python3-rosbag / python3-sensor-msgs absent";
  const std::string bag = WriteBag("early.bag", "--compression bz2");
  const std::string early = Path("early_patched.bag");
  fs::copy_file(bag, early);
  ASSERT_GT(PatchIndexRecordsAsEarlyRosbag(early), 5);
  // rosbag itself reads the patched bag: its message count is unchanged.
  const std::string count =
      "/usr/bin/python3 -c \"import rosbag, sys; sys.exit(0 if "
      "rosbag.Bag('" +
      early + "').get_message_count() == rosbag.Bag('" + bag + "').get_message_count() else 1)\"";
  ASSERT_EQ(std::system(count.c_str()), 0);
  const CommandRun run = Lkcalib("import --bag " + early +
                                 " --depth-topic /camera/depth/image_raw --out " + Path("early"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ExpectSameCapture(source_, Path("early"), {0, 1, 2, 3, 4});
}

TEST_F(ImportCommand, SeveralPublishersAndChunksOutOfTimeOrderImport) {
  if (!HavePythonRosbag()) GTEST_SKIP() << "python3-rosbag / python3-sensor-msgs absent";
  const std::string bag = WriteBag("merged.bag", "--publishers 2 --reverse --compression lz4");
  const CommandRun run = Lkcalib("import --bag " + bag +
                                 " --depth-topic /camera/depth/image_raw --out " + Path("merged"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ExpectSameCapture(source_, Path("merged"), {0, 1, 2, 3, 4});
}

TEST_F(ImportCommand, ABagWithoutMessagesSaysSo) {
  if (!HavePythonRosbag()) GTEST_SKIP() << "python3-rosbag / python3-sensor-msgs absent";
  const std::string bag = WriteBag("empty.bag", "--empty");
  const CommandRun run = Lkcalib("import --bag " + bag + " --out " + Path("empty"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "lkcalib: " + bag + ": no messages: the recording has no topics to import\n");
  EXPECT_FALSE(fs::exists(Path("empty")));
}

std::vector<std::string> FilesUnder(const std::string& folder, const std::string& sub) {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(fs::path(folder) / sub))
    files.push_back(entry.path().filename().string());
  std::sort(files.begin(), files.end());
  return files;
}

TEST_F(ImportCommand, ARecordingOfOneDeviceImportsThatDevice) {
  if (!HavePythonRosbag()) GTEST_SKIP() << "python3-rosbag / python3-sensor-msgs absent";
  const std::string laser_bag = WriteBag("laser.bag", "--laser-only");
  const CommandRun laser = Lkcalib("import --bag " + laser_bag + " --out " + Path("laser"));
  ASSERT_EQ(laser.exit_code, 0) << laser.err;
  EXPECT_NE(laser.err.find("note: no sensor_msgs/Image topic: a laser-only dataset"),
            std::string::npos)
      << laser.err;
  const lkcalib::Dataset dataset = lkcalib::ReadDataset(Path("laser"));
  ASSERT_EQ(dataset.streams.size(), 1u);
  ASSERT_EQ(dataset.poses.size(), 5u);  // split on the scans' own gaps
  const lkcalib::Dataset source = lkcalib::ReadDataset(source_);
  for (size_t k = 0; k < 5; ++k) {
    const auto a =
        lkcalib::ReadLaserCsv(source.Path(source.poses[k].File("laser")), source.Laser().laser);
    const auto b =
        lkcalib::ReadLaserCsv(dataset.Path(dataset.poses[k].File("laser")), dataset.Laser().laser);
    for (size_t i = 0; i < a.ranges.size(); ++i) {
      ASSERT_EQ(a.ranges[i].has_value(), b.ranges[i].has_value()) << k << " " << i;
      if (a.ranges[i]) EXPECT_NEAR(*b.ranges[i], *a.ranges[i], 1e-6);
    }
    const lkcalib::LaserScanSeries every = lkcalib::ReadLaserScansCsv(
        dataset.Path(dataset.poses[k].raw.at("laser")), dataset.Laser().laser);
    EXPECT_EQ(every.scans.size(), 5u);  // the median's five scans, each kept
  }
  // Without depth, --poses-at picks the scans around each time: poses 1 and 3 again.
  const CommandRun at =
      Lkcalib("import --bag " + laser_bag + " --poses-at 3.75,10.75 --out " + Path("at"));
  ASSERT_EQ(at.exit_code, 0) << at.err;
  EXPECT_EQ(lkcalib::testing::Slurp(Path("at/laser/000.csv")),
            lkcalib::testing::Slurp(Path("laser/laser/001.csv")));
  EXPECT_EQ(lkcalib::testing::Slurp(Path("at/laser/001.csv")),
            lkcalib::testing::Slurp(Path("laser/laser/003.csv")));
  // The same bag with a camera, told to leave it out, gives the same laser files; told to
  // leave the laser out, the depth files of the full import.
  const std::string full = WriteBag("full.bag", "");
  const CommandRun no_depth = Lkcalib("import --bag " + full + " --no-depth --out " + Path("nd"));
  ASSERT_EQ(no_depth.exit_code, 0) << no_depth.err;
  EXPECT_EQ(no_depth.err.find("note:"), std::string::npos) << no_depth.err;
  EXPECT_EQ(FilesUnder(Path("nd"), "laser"), FilesUnder(Path("laser"), "laser"));
  for (const std::string& file : FilesUnder(Path("nd"), "laser")) {
    EXPECT_EQ(lkcalib::testing::Slurp(Path("nd/laser/" + file)),
              lkcalib::testing::Slurp(Path("laser/laser/" + file)))
        << file;
  }
  const CommandRun no_laser =
      Lkcalib("import --bag " + full + " --depth-topic /camera/depth/image_raw --no-laser --out " +
              Path("nl"));
  ASSERT_EQ(no_laser.exit_code, 0) << no_laser.err;
  const CommandRun both =
      Lkcalib("import --bag " + full + " --depth-topic /camera/depth/image_raw --out " + Path("b"));
  ASSERT_EQ(both.exit_code, 0) << both.err;
  EXPECT_FALSE(fs::exists(Path("nl/laser/000.csv")));
  for (const std::string& file : FilesUnder(Path("nl"), "depth")) {
    EXPECT_EQ(lkcalib::testing::Slurp(Path("nl/depth/" + file)),
              lkcalib::testing::Slurp(Path("b/depth/" + file)))
        << file;
  }
  const CommandRun conflict =
      Lkcalib("import --bag " + full + " --no-depth --depth-topic /camera/depth/image_raw --out " +
              Path("c"));
  EXPECT_EQ(conflict.exit_code, 2);
  EXPECT_NE(conflict.err.find("--no-depth"), std::string::npos) << conflict.err;
}

// The real URG-04LX recording (a robot standing, then driving off): imported laser-only as
// one pose of 360 scans; its random error from the static start is millimetres.
TEST_F(ImportCommand, TheRealUrgRecordingGivesItsRandomError) {
  const std::string bag = kReal + "hokuyo_urg04lx_bag/laser_scan_matcher_demo.bag";
  if (!fs::exists(bag)) GTEST_SKIP() << bag << " absent";
  const CommandRun import = Lkcalib("import --bag " + bag + " --out " + Path("urg"));
  ASSERT_EQ(import.exit_code, 0) << import.err;
  EXPECT_NE(import.out.find("laser 360 scans"), std::string::npos) << import.out;
  const CommandRun noise =
      Lkcalib("laser-noise --dataset " + Path("urg") + " --out " + Path("noise"));
  ASSERT_EQ(noise.exit_code, 0) << noise.err;
  EXPECT_NE(noise.out.find("static span 0.."), std::string::npos) << noise.out;
  // from_m,to_m,beams,outliers,sigma_m,...: 0.5-1 m and 2-3 m.
  const std::string ranges = lkcalib::testing::Slurp(Path("noise/ranges.csv"));
  auto sigma_of = [&](const std::string& from) {
    const size_t row = ranges.find("\n" + from + ",");
    std::stringstream line(ranges.substr(row + 1, ranges.find('\n', row + 1) - row - 1));
    std::string field;
    for (int k = 0; k < 5; ++k) std::getline(line, field, ',');
    return std::stod(field);
  };
  EXPECT_GT(sigma_of("0.50"), 0.002);
  EXPECT_LT(sigma_of("0.50"), 0.004);
  EXPECT_GT(sigma_of("2.00"), 0.003);
  EXPECT_LT(sigma_of("2.00"), 0.006);
  const CommandRun bad = Lkcalib("laser-noise --dataset " + Path("urg") + " --scans 9:3");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--scans: expected FIRST:LAST"), std::string::npos) << bad.err;
}

}  // namespace
