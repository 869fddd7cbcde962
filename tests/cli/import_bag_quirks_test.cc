// ROS 1 bags as rosbag reads them (import/ros1_bag_check.h, its list of writers' quirks):
// bags that rosbag reads are imported, or refused for what they hold, never for their
// structure. Written by Debian's python3-rosbag, then, for the early-rosbag index records,
// patched the way rosbag of 2010 wrote them; the real 2010 and 2022 recordings of the same
// URG-04LX scans when they are at hand (../shared, or LKCALIB_URG_2010_BAG).
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "cli/import_test_fixture.h"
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

}  // namespace
