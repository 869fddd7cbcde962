// The import stage's parts on bytes and files built here: CDR decoding in both byte
// orders, the MCAP reader on the committed fixtures (written by the MCAP project's own
// writer, tests/data/mcap/) and on damaged copies of them, the ROS1 bag structure check,
// pose splitting, the rostopic CSV and PCD readers, and the message conversions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/import/cdr.h"
#include "lkcalib/import/file_import.h"
#include "lkcalib/import/mcap_recording.h"
#include "lkcalib/import/pcd_scan.h"
#include "lkcalib/import/pose_split.h"
#include "lkcalib/import/ros1_bag_check.h"
#include "lkcalib/import/ros_messages.h"
#include "testing/files.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;

const std::string kMcap = std::string(LKCALIB_SOURCE_DIR) + "/tests/data/mcap/";

// A CDR writer for the tests: the same alignment rules, written independently of cdr.cc.
class CdrBytes {
 public:
  explicit CdrBytes(bool little) : little_(little) {
    bytes_ = {0, static_cast<std::uint8_t>(little ? 1 : 0), 0, 0};
  }
  template <typename T>
  CdrBytes& Put(T value) {
    while ((bytes_.size() - 4) % sizeof(T)) bytes_.push_back(0);
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    if (!little_) std::reverse(raw, raw + sizeof(T));
    bytes_.insert(bytes_.end(), raw, raw + sizeof(T));
    return *this;
  }
  CdrBytes& String(const std::string& text) {
    Put<std::uint32_t>(static_cast<std::uint32_t>(text.size() + 1));
    bytes_.insert(bytes_.end(), text.begin(), text.end());
    bytes_.push_back(0);
    return *this;
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  bool little_;
  std::vector<std::uint8_t> bytes_;
};

std::vector<std::uint8_t> LaserScanCdr(bool little) {
  CdrBytes cdr(little);
  cdr.Put<std::int32_t>(1700000000).Put<std::uint32_t>(5).String("laser");
  for (float v : {-0.5F, 0.5F, 0.25F, 0.0F, 0.1F, 0.05F, 4.0F}) cdr.Put<float>(v);
  cdr.Put<std::uint32_t>(5);
  for (float v : {1.0F, NAN, INFINITY, 4.5F, 0.01F}) cdr.Put<float>(v);
  cdr.Put<std::uint32_t>(0);
  return cdr.bytes();
}

TEST(Cdr, LaserScanDecodesInBothByteOrdersAndBadBeamsAreInvalid) {
  for (bool little : {true, false}) {
    const std::vector<std::uint8_t> bytes = LaserScanCdr(little);
    const LaserScanMessage scan = DecodeCdrLaserScan(bytes.data(), bytes.size(), "m");
    EXPECT_EQ(scan.frame_id, "laser");
    EXPECT_FLOAT_EQ(scan.angle_min, -0.5F);
    EXPECT_FLOAT_EQ(scan.range_max, 4.0F);
    ASSERT_EQ(scan.ranges.size(), 5u);
    const LaserScanRecord record = ToLaserScan(scan, LaserGeometryOf(scan, "m"));
    ASSERT_TRUE(record.ranges[0]);
    EXPECT_DOUBLE_EQ(*record.ranges[0], 1.0);
    EXPECT_FALSE(record.ranges[1]);  // NaN
    EXPECT_FALSE(record.ranges[2]);  // inf
    EXPECT_FALSE(record.ranges[3]);  // beyond range_max
    EXPECT_FALSE(record.ranges[4]);  // below range_min
    EXPECT_DOUBLE_EQ(record.angles[4], -0.5 + 4 * 0.25);
  }
}

TEST(Cdr, ATruncatedMessageNamesTheFieldNeverReadsPastIt) {
  const std::vector<std::uint8_t> bytes = LaserScanCdr(true);
  for (size_t cut : {size_t{2}, size_t{10}, size_t{30}, bytes.size() - 9}) {
    try {
      DecodeCdrLaserScan(bytes.data(), cut, "scan.mcap: record at byte 7");
      FAIL() << "cut " << cut << " decoded";
    } catch (const InputError& error) {
      EXPECT_EQ(std::string(error.what()).rfind("scan.mcap: record at byte 7: CDR", 0), 0u)
          << error.what();
    }
  }
}

TEST(Cdr, ImageAndCameraInfoDecode) {
  CdrBytes image(true);
  image.Put<std::int32_t>(1).Put<std::uint32_t>(2).String("cam");
  image.Put<std::uint32_t>(1).Put<std::uint32_t>(2).String("16UC1").Put<std::uint8_t>(0);
  image.Put<std::uint32_t>(4).Put<std::uint32_t>(4);
  for (std::uint8_t b : {0x10, 0x27, 0x00, 0x00}) image.Put<std::uint8_t>(b);
  const ImageMessage message = DecodeCdrImage(image.bytes().data(), image.bytes().size(), "m");
  const DepthImage depth = ToDepthImage(message, "m");
  ASSERT_EQ(depth.values.size(), 2u);
  EXPECT_EQ(depth.values[0], 10000);
  EXPECT_EQ(depth.values[1], 0);

  CdrBytes info(false);
  info.Put<std::int32_t>(1).Put<std::uint32_t>(2).String("cam");
  info.Put<std::uint32_t>(480).Put<std::uint32_t>(640).String("plumb_bob");
  info.Put<std::uint32_t>(5);
  for (int i = 0; i < 5; ++i) info.Put<double>(0.0);
  for (double k : {570.0, 0.0, 320.0, 0.0, 571.0, 240.0, 0.0, 0.0, 1.0}) info.Put<double>(k);
  const CameraInfoMessage camera =
      DecodeCdrCameraInfo(info.bytes().data(), info.bytes().size(), "m");
  const DepthIntrinsics intrinsics = ToDepthIntrinsics(camera, 0.075, "m");
  EXPECT_EQ(intrinsics.width, 640);
  EXPECT_DOUBLE_EQ(intrinsics.fy, 571.0);
  EXPECT_DOUBLE_EQ(intrinsics.cy, 240.0);
}

TEST(RosMessages, DepthEncodingsFollowRep118) {
  ImageMessage image;
  image.width = 3;
  image.height = 1;
  image.encoding = "32FC1";
  image.step = 12;
  const float metres[3] = {1.2344F, NAN, -1.0F};
  image.data.resize(12);
  std::memcpy(image.data.data(), metres, 12);
  const DepthImage depth = ToDepthImage(image, "m");
  EXPECT_EQ(depth.values[0], 1234);
  EXPECT_EQ(depth.values[1], 0);
  EXPECT_EQ(depth.values[2], 0);
  image.encoding = "rgb8";
  EXPECT_THROW(ToDepthImage(image, "m"), InputError);
  image.encoding = "16UC1";
  image.step = 2;  // shorter than a row
  EXPECT_THROW(ToDepthImage(image, "m"), InputError);
}

struct FixtureCase {
  const char* file;
  bool indexed;
  size_t depth_images, scans;
};

TEST(Mcap, TheFixturesReadWithAndWithoutTheirIndex) {
  for (const FixtureCase& c : {FixtureCase{"capture_zstd.mcap", true, 10, 25},
                               FixtureCase{"capture_lz4.mcap", true, 2, 10},
                               FixtureCase{"capture_chunks_unindexed.mcap", false, 2, 10},
                               FixtureCase{"capture_unchunked.mcap", false, 2, 10}}) {
    SCOPED_TRACE(c.file);
    McapRecording recording(kMcap + c.file);
    EXPECT_EQ(recording.Indexed(), c.indexed);
    const std::vector<TopicInfo> topics = recording.Topics();
    ASSERT_EQ(topics.size(), 4u);
    size_t depth = 0, scans = 0;
    std::int64_t last = 0;
    recording.Visit({"/scan", "/camera/depth/image_raw"}, [&](const RecordedMessage& message) {
      if (message.Topic() == "/scan") {
        EXPECT_EQ(message.Scan().ranges.size(), 682u);
        ++scans;
      } else {
        const DepthImage image = ToDepthImage(message.Image(), message.Where());
        EXPECT_EQ(image.width, 640);
        ++depth;
      }
      last = std::max(last, message.TimeNs());
    });
    EXPECT_EQ(depth, c.depth_images);
    EXPECT_EQ(scans, c.scans);
    EXPECT_GT(last, std::int64_t{1700000000} * 1000000000);
  }
}

std::vector<std::uint8_t> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

// Every way of damaging a file is an InputError naming the file and a byte offset.
void ExpectDamageRefused(std::vector<std::uint8_t> bytes, const std::string& what) {
  SCOPED_TRACE(what);
  try {
    McapRecording recording(std::move(bytes), "damaged.mcap");
    const std::vector<TopicInfo> topics = recording.Topics();
    std::vector<std::string> names;
    for (const TopicInfo& t : topics) names.push_back(t.topic);
    recording.Visit(names, [](const RecordedMessage& message) {
      if (message.Topic() == "/camera/depth/image_raw")
        ToDepthImage(message.Image(), message.Where());
      if (message.Topic() == "/scan") message.Scan();
    });
    FAIL() << "read without an error";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("damaged.mcap: ", 0), 0u) << message;
    EXPECT_NE(message.find("byte"), std::string::npos) << message;
  }
}

TEST(Mcap, DamagedFilesAreRefusedByPlace) {
  const std::vector<std::uint8_t> zstd = ReadBytes(kMcap + "capture_zstd.mcap");
  const std::vector<std::uint8_t> plain = ReadBytes(kMcap + "capture_chunks_unindexed.mcap");
  ExpectDamageRefused({zstd.begin(), zstd.begin() + 4}, "no magic");
  ExpectDamageRefused({plain.begin(), plain.begin() + plain.size() / 2}, "truncated, no index");
  std::vector<std::uint8_t> flipped = plain;
  flipped[plain.size() / 3] ^= 0xFF;  // inside a chunk: its CRC no longer matches
  ExpectDamageRefused(flipped, "a flipped byte in an uncompressed chunk");
  std::vector<std::uint8_t> zflipped = zstd;
  zflipped[zstd.size() / 4] ^= 0x55;
  ExpectDamageRefused(zflipped, "a flipped byte in a zstd chunk");
}

TEST(PoseSplit, GapsSplitPosesAndScansJoinTheirWindow) {
  const std::vector<double> depth = {10.0, 10.03, 10.07, 13.0, 13.03, 20.0};
  const std::vector<double> scans = {9.8, 10.05, 10.5, 12.0, 13.01, 19.9, 25.0};
  const std::vector<SelectedPose> poses = SplitPoses(depth, scans, {}, {1.0, {}}, "rec");
  ASSERT_EQ(poses.size(), 3u);
  EXPECT_EQ(*poses[0].depth, 0u);
  EXPECT_EQ(poses[0].scans, (std::vector<size_t>{0, 1, 2}));  // window 9.5 .. 10.57
  EXPECT_EQ(*poses[1].depth, 3u);
  EXPECT_EQ(poses[1].scans, (std::vector<size_t>{4}));
  EXPECT_EQ(poses[2].scans, (std::vector<size_t>{5}));
  EXPECT_NEAR(poses[1].time, 13.0 - 9.8, 1e-12);  // from the earliest message

  const std::vector<SelectedPose> at = SplitPoses(depth, scans, {}, {1.0, {3.225}}, "rec");
  ASSERT_EQ(at.size(), 1u);
  EXPECT_EQ(*at[0].depth, 4u);  // 13.03 is nearest to 9.8 + 3.225
  EXPECT_THROW(SplitPoses(depth, scans, {}, {1.0, {100.0}}, "rec"), InputError);
  EXPECT_THROW(SplitPoses(depth, scans, {}, {0.0, {}}, "rec"), InputError);
}

TEST(PoseSplit, LaserOnlyPosesNeverSpanTwoFiles) {
  const std::vector<double> scans = {0.0, 0.1, 0.2, 0.3, 0.4};
  const std::vector<SelectedPose> poses = SplitPoses({}, scans, {0, 0, 1, 1, 1}, {1.0, {}}, "f");
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_FALSE(poses[0].depth);
  EXPECT_EQ(poses[0].scans, (std::vector<size_t>{0, 1}));
  EXPECT_EQ(poses[1].scans, (std::vector<size_t>{2, 3, 4}));
}

std::string RostopicCsv(const std::string& third_range) {
  std::ostringstream csv;
  csv << "%time,field.header.seq,field.header.stamp,field.header.frame_id,field.angle_min,"
         "field.angle_max,field.angle_increment,field.time_increment,field.scan_time,"
         "field.range_min,field.range_max,field.ranges0,field.ranges1,field.ranges2,"
         "field.intensities0,field.intensities1,field.intensities2\n";
  csv << "1500000000000000000,1,1500000000000000000,laser,-0.1,0.1,0.1,0,0.1,0.05,10.0,"
         "1.5,inf,"
      << third_range << ",1,2,3\n";
  csv << "1500000000100000000,2,1500000000100000000,laser,-0.1,0.1,0.1,0,0.1,0.05,10.0,"
         "1.7,nan,0.01,1,2,3\n";
  return csv.str();
}

TEST(RostopicCsv, RowsAreScansWithInvalidBeamsEmpty) {
  const RostopicScans scans = ParseRostopicLaserCsv(RostopicCsv("2.5"), "scan.txt");
  ASSERT_EQ(scans.scans.size(), 2u);
  EXPECT_EQ(scans.geometry.beams, 3);
  EXPECT_DOUBLE_EQ(scans.geometry.range_min, 0.05);
  EXPECT_NEAR(scans.times[1] - scans.times[0], 0.1, 1e-6);
  EXPECT_DOUBLE_EQ(*scans.scans[0].ranges[0], 1.5);
  EXPECT_FALSE(scans.scans[0].ranges[1]);
  EXPECT_DOUBLE_EQ(*scans.scans[0].ranges[2], 2.5);
  EXPECT_FALSE(scans.scans[1].ranges[1]);
  EXPECT_FALSE(scans.scans[1].ranges[2]);  // below range_min
  EXPECT_DOUBLE_EQ(*scans.scans[0].intensities[2], 3.0);
  try {
    ParseRostopicLaserCsv(RostopicCsv("2.5x"), "scan.txt");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "scan.txt: line 2: field.ranges2: expected a number, inf or nan, got \"2.5x\"");
  }
  EXPECT_THROW(ParseRostopicLaserCsv("%time,field.angle_min\n1,2\n", "scan.txt"), InputError);
}

const char kPcdHeader[] =
    "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 4\nHEIGHT 1\n"
    "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\n";

TEST(Pcd, AsciiBinaryAndCompressedGiveTheSameReturns) {
  const float points[4][3] = {
      {1.0F, 0.0F, 0.0F}, {0.0F, 0.0F, 0.0F}, {0.0F, 2.0F, 0.0F}, {-1.0F, 0.01F, 0.0F}};
  std::ostringstream ascii;
  ascii << kPcdHeader << "DATA ascii\n";
  for (const auto& p : points) ascii << p[0] << " " << p[1] << " " << p[2] << "\n";
  std::string binary = std::string(kPcdHeader) + "DATA binary\n";
  binary.append(reinterpret_cast<const char*>(points), sizeof(points));
  // binary_compressed: the fields one after the other, as LZF literal runs (each control
  // byte < 32 copies that many + 1 bytes), which any LZF decoder must accept.
  std::string planar;
  for (int f = 0; f < 3; ++f) {
    for (const auto& p : points) planar.append(reinterpret_cast<const char*>(&p[f]), 4);
  }
  std::string lzf;
  for (size_t i = 0; i < planar.size(); i += 16) {
    lzf += static_cast<char>(15);
    lzf += planar.substr(i, 16);
  }
  std::string compressed = std::string(kPcdHeader) + "DATA binary_compressed\n";
  const std::uint32_t sizes[2] = {static_cast<std::uint32_t>(lzf.size()),
                                  static_cast<std::uint32_t>(planar.size())};
  compressed.append(reinterpret_cast<const char*>(sizes), 8);
  compressed += lzf;
  for (const std::string& text : {ascii.str(), binary, compressed}) {
    const auto returns = ParsePcdPoints(text, "scan.pcd");
    ASSERT_EQ(returns.size(), 3u);  // (0, 0, 0) is a missing return
    EXPECT_DOUBLE_EQ(returns[1][1], 2.0);
    EXPECT_DOUBLE_EQ(returns[2][1], static_cast<double>(0.01F));
  }
  try {
    ParsePcdPoints(std::string(kPcdHeader) + "DATA binary\n" + binary.substr(binary.size() - 20),
                   "scan.pcd");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("scan.pcd: line 10: DATA: expected 48 bytes"),
              std::string::npos)
        << error.what();
  }
  EXPECT_THROW(ParsePcdPoints("", "scan.pcd"), InputError);
  EXPECT_THROW(ParsePcdPoints(std::string(kPcdHeader) + "COLUMNS x\nDATA ascii\n", "scan.pcd"),
               InputError);
}

TEST(Pcd, BinningPutsEachReturnOnItsBeam) {
  std::vector<std::array<double, 2>> scan;
  for (int k = 0; k < 10; ++k) {
    if (k == 4) continue;  // a missing beam
    const double angle = -0.5 + 0.1 * k;
    scan.push_back({2.0 * std::cos(angle), 2.0 * std::sin(angle)});
  }
  const BinnedScans binned = BinScans({scan}, 0.0, "folder");
  EXPECT_NEAR(binned.geometry.angle_increment, 0.1, 1e-9);
  EXPECT_EQ(binned.geometry.beams, 10);
  EXPECT_FALSE(binned.scans[0].ranges[4]);
  EXPECT_NEAR(*binned.scans[0].ranges[7], 2.0, 1e-12);
}

TEST(Ros1BagCheck, NotABagAndATruncatedBagAreRefusedByPlace) {
  const fs::path folder = testing::FreshFolder("lkcalib_bagcheck");
  const std::string path = (folder / "x.bag").string();
  std::ofstream(path) << "#ROSBAG V1.2\n";
  try {
    CheckRos1BagStructure(path);
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(
        std::string(error.what()).rfind(path + ": byte 0: expected the line '#ROSBAG V2.0'", 0),
        0u);
  }
  // A bag header whose header_len runs past the end.
  std::ofstream(path, std::ios::binary) << "#ROSBAG V2.0\n" << std::string("\xff\xff\x00\x00", 4);
  try {
    CheckRos1BagStructure(path);
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("byte 13: header_len"), std::string::npos)
        << error.what();
  }
  fs::remove_all(folder);
}

}  // namespace
}  // namespace lkcalib
