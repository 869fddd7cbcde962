// The rosbag2 sqlite3 reader (import/rosbag2_sqlite.h) on bags written by Python's sqlite3
// in rosbag2's layouts (tests/data/rosbag2/make_db3_fixtures.py, CDR from the npm
// serialiser), on layouts changed here with SQL, on the real .db3 files rosbag2's own tests
// ship (../shared/data/real/rosbag2_sqlite3/, skipped when absent), and on damaged files.
#include "lkcalib/import/rosbag2_sqlite.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "lkcalib/common/error.h"
#include "testing/errors.h"
#include "testing/files.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;

const std::string kFixtures = std::string(LKCALIB_SOURCE_DIR) + "/tests/data/rosbag2/";
const std::string kReal = std::string(LKCALIB_SOURCE_DIR) + "/../shared/data/real/rosbag2_sqlite3/";

struct Read {
  std::vector<std::vector<float>> scans;
  int depth_images = 0, camera_infos = 0;
  std::vector<std::int64_t> times;
};

Read ReadAll(Recording& recording) {
  Read read;
  recording.Visit({"/scan", "/camera/depth/image_raw", "/camera/depth/camera_info"},
                  [&](const RecordedMessage& message) {
                    read.times.push_back(message.TimeNs());
                    if (message.Topic() == "/scan") read.scans.push_back(message.Scan().ranges);
                    if (message.Topic() == "/camera/depth/image_raw") {
                      EXPECT_EQ(message.Image().width, 640u);
                      ++read.depth_images;
                    }
                    if (message.Topic() == "/camera/depth/camera_info") {
                      EXPECT_EQ(message.CameraInfo().k[0], message.CameraInfo().k[4]);
                      ++read.camera_infos;
                    }
                  });
  return read;
}

// Scans equal bit for bit (their invalid beams are NaN, which no == matches).
bool SameBits(const std::vector<std::vector<float>>& a, const std::vector<std::vector<float>>& b) {
  if (a.size() != b.size()) return false;
  for (size_t s = 0; s < a.size(); ++s) {
    if (a[s].size() != b[s].size() ||
        std::memcmp(a[s].data(), b[s].data(), a[s].size() * sizeof(float)) != 0)
      return false;
  }
  return true;
}

void Sql(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* error = nullptr;
  EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error), SQLITE_OK)
      << (error ? error : "");
  sqlite3_free(error);
  sqlite3_close(db);
}

// The split, message-compressed bag through its folder: both files in order, every message
// decompressed and decoded, times in order across the split (inside pose 0).
TEST(Rosbag2Sqlite, ASplitZstdBagReadsThroughItsMetadata) {
  Rosbag2Sqlite bag(kFixtures + "capture");
  ASSERT_EQ(bag.Files().size(), 2u);
  EXPECT_EQ(fs::path(bag.Files()[1]).filename(), "capture_1.db3");
  const std::vector<TopicInfo> topics = bag.Topics();
  ASSERT_EQ(topics.size(), 4u);
  EXPECT_EQ(topics[0].topic, "/scan");
  EXPECT_EQ(topics[0].type, kLaserScanType);
  const Read read = ReadAll(bag);
  EXPECT_EQ(read.scans.size(), 10u);
  EXPECT_EQ(read.depth_images, 2);
  EXPECT_EQ(read.camera_infos, 2);
  EXPECT_TRUE(std::is_sorted(read.times.begin(), read.times.end()));
  for (const auto& scan : read.scans) EXPECT_EQ(scan.size(), 682u);
  // The metadata.yaml itself names the bag too.
  Rosbag2Sqlite through_yaml(kFixtures + "capture/metadata.yaml");
  EXPECT_TRUE(SameBits(ReadAll(through_yaml).scans, read.scans));
}

// The first layout (no offered_qos_profiles, no schema table, uncompressed) and a layout
// with its columns in another order and more of them read alike: columns go by name.
TEST(Rosbag2Sqlite, EveryLayoutReadsTheSameMessages) {
  const testing::TempFolder folder("rosbag2_layouts");
  Rosbag2Sqlite split(kFixtures + "capture");
  const Read all = ReadAll(split);
  Rosbag2Sqlite eloquent(kFixtures + "eloquent_pose0.db3");
  const Read pose0 = ReadAll(eloquent);
  ASSERT_EQ(pose0.scans.size(), 5u);
  EXPECT_EQ(pose0.depth_images, 1);
  EXPECT_TRUE(SameBits(pose0.scans, {all.scans.begin(), all.scans.begin() + 5}));

  const std::string shuffled = (folder.path() / "shuffled.db3").string();
  fs::copy_file(kFixtures + "eloquent_pose0.db3", shuffled);
  Sql(shuffled,
      "CREATE TABLE t2(type_description_hash TEXT NOT NULL DEFAULT '', serialization_format "
      "TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL DEFAULT '', type TEXT NOT NULL, name "
      "TEXT NOT NULL, id INTEGER PRIMARY KEY);"
      "INSERT INTO t2(serialization_format, type, name, id) SELECT serialization_format, type, "
      "name, id FROM topics; DROP TABLE topics; ALTER TABLE t2 RENAME TO topics;"
      "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL);"
      "INSERT INTO schema VALUES (3, 'humble');");
  Rosbag2Sqlite changed(shuffled);
  EXPECT_EQ(changed.Topics().size(), 4u);
  EXPECT_TRUE(SameBits(ReadAll(changed).scans, pose0.scans));
}

// rosbag2's own test bags: the topics of every schema they were written in; nothing is
// written beside them (they are opened immutable).
TEST(Rosbag2Sqlite, TheRealBagsListTheirTopicsAndStayUntouched) {
  if (!fs::exists(kReal + "talker.db3")) GTEST_SKIP() << kReal << " absent";
  Rosbag2Sqlite talker(kReal + "talker.db3");
  const std::vector<TopicInfo> topics = talker.Topics();
  ASSERT_EQ(topics.size(), 3u);
  EXPECT_EQ(topics[0].topic, "/rosout");
  EXPECT_EQ(topics[0].type, "rcl_interfaces/Log");
  EXPECT_EQ(topics[2].topic, "/topic");
  EXPECT_EQ(topics[2].type, "std_msgs/String");
  int strings = 0;
  talker.Visit({"/topic"}, [&](const RecordedMessage& message) {
    ++strings;
    EXPECT_GT(message.TimeNs(), std::int64_t{1585866235} * 1000000000);
    // A std_msgs/String is not a scan: decoding it as one is an error naming the message.
    const std::string error = testing::InputErrorOf([&] { message.Scan(); });
    EXPECT_NE(error.find("talker.db3: message "), std::string::npos) << error;
  });
  EXPECT_EQ(strings, 10);
  EXPECT_FALSE(fs::exists(kReal + "talker.db3-shm"));
  EXPECT_FALSE(fs::exists(kReal + "talker.db3-wal"));
  Rosbag2Sqlite cdr(kReal + "cdr_test_0.db3");
  ASSERT_EQ(cdr.Topics().size(), 2u);
  EXPECT_EQ(cdr.Topics()[1].type, "test_msgs/Arrays");
}

// Each bad input is one InputError naming the file and what was expected.
TEST(Rosbag2Sqlite, BadFilesAreRefusedByName) {
  const testing::TempFolder folder("rosbag2_bad");
  const fs::path text = folder.path() / "notes.db3";
  std::ofstream(text) << "not a database at all, just some text\n";
  EXPECT_EQ(testing::InputErrorOf([&] { Rosbag2Sqlite bag(text.string()); }),
            text.string() + ": header: expected an SQLite 3 database (a rosbag2 .db3 file)");

  const std::string empty = (folder.path() / "empty.db3").string();
  Sql(empty, "CREATE TABLE unrelated(x INTEGER);");
  EXPECT_NE(testing::InputErrorOf([&] {
              Rosbag2Sqlite bag(empty);
            }).find(empty + ": topics: expected rosbag2's table topics"),
            std::string::npos);

  // Damaged pages: an error, never a crash.
  const std::string damaged = (folder.path() / "damaged.db3").string();
  fs::copy_file(kFixtures + "eloquent_pose0.db3", damaged);
  {
    std::fstream file(damaged, std::ios::in | std::ios::out | std::ios::binary);
    for (std::streamoff at = 4096; at < 20 * 4096; at += 4096) {
      file.seekp(at + 7);
      file.write("\xff\xff\xff\xff\x00\x13", 6);
    }
  }
  try {
    Rosbag2Sqlite bag(damaged);
    ReadAll(bag);
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()).rfind(damaged, 0), 0u) << error.what();
  }

  // metadata.yaml: compressed messages whose data is not zstd; whole-file compression; mcap.
  const fs::path bag = folder.path() / "bag";
  fs::create_directories(bag);
  fs::copy_file(kFixtures + "eloquent_pose0.db3", bag / "bag_0.db3");
  auto metadata = [&](const std::string& extra) {
    std::ofstream(bag / "metadata.yaml")
        << "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n"
        << "  relative_file_paths: [bag_0.db3]\n"
        << extra;
  };
  metadata("  compression_format: zstd\n  compression_mode: MESSAGE\n");
  Rosbag2Sqlite compressed(bag.string());
  EXPECT_NE(testing::InputErrorOf([&] { ReadAll(compressed); })
                .find("bag_0.db3: message 1 on /camera/depth/camera_info: data: expected a zstd "
                      "frame"),
            std::string::npos);
  metadata("  compression_format: zstd\n  compression_mode: FILE\n");
  EXPECT_NE(testing::InputErrorOf([&] { Rosbag2Sqlite b(bag.string()); }).find("zstd -d"),
            std::string::npos);
  std::ofstream(bag / "metadata.yaml")
      << "rosbag2_bagfile_information:\n  storage_identifier: mcap\n"
      << "  relative_file_paths: [bag_0.mcap]\n";
  EXPECT_NE(testing::InputErrorOf([&] { Rosbag2Sqlite b(bag.string()); }).find("--mcap"),
            std::string::npos);
  std::ofstream(bag / "metadata.yaml")
      << "rosbag2_bagfile_information:\n  relative_file_paths: [bag_7.db3]\n";
  EXPECT_NE(testing::InputErrorOf([&] {
              Rosbag2Sqlite b(bag.string());
            }).find("relative_file_paths[0]: no such file"),
            std::string::npos);
  fs::remove(bag / "metadata.yaml");
  EXPECT_NE(testing::InputErrorOf([&] { Rosbag2Sqlite b(bag.string()); }).find("metadata.yaml"),
            std::string::npos);
}

}  // namespace
}  // namespace lkcalib
