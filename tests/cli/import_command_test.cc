// `lkcalib import` as a user runs it, on recordings written by independent writers: ROS1
// bags written here by Debian's python3-rosbag (tests/import/write_ros1_bag.py) from a
// simulated capture, the committed MCAP fixtures written by the MCAP project's writer
// from the same capture (tests/data/mcap/), a TUM RGB-D folder with a rostopic laser CSV,
// and the real captures in ../shared/data/real/ (skipped when absent). Each import is
// compared with the source; bad input exits 2 and leaves what was there.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>

#include "cli/import_test_fixture.h"
#include "lkcalib/io/dataset.h"

namespace {

using import_test::ExpectSameCapture;
using import_test::HavePythonRosbag;
using import_test::ImportCommand;
using import_test::kReal;
using import_test::kSource;
using lkcalib::CommandRun;
using lkcalib::Dataset;
namespace fs = std::filesystem;

TEST_F(ImportCommand, Python3RosbagBagsImportAsTheSimulatedCapture) {
  if (!HavePythonRosbag()) GTEST_SKIP() << "python3-rosbag / python3-sensor-msgs absent";
  for (const std::string compression : {"none", "bz2", "lz4"}) {
    SCOPED_TRACE(compression);
    const std::string bag = WriteBag(compression + ".bag", "--compression " + compression);
    const CommandRun run =
        Lkcalib("import --bag " + bag + " --depth-topic /camera/depth/image_raw --out " +
                Path(compression));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("5 poses, 5 with both devices"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("laser 5 scans"), std::string::npos) << run.out;
    ExpectSameCapture(source_, Path(compression), {0, 1, 2, 3, 4});
  }
  // 32FC1 depth in metres comes back to the same millimetres.
  const std::string bag = WriteBag("metres.bag", "--encoding 32FC1 --gap 1.5");
  const CommandRun run =
      Lkcalib("import --bag " + bag + " --depth-topic /camera/depth/image_raw --out " + Path("m"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ExpectSameCapture(source_, Path("m"), {0, 1, 2, 3, 4});
  // And the dataset is one `extract` takes, whole-image plane search and all.
  const CommandRun extract = Lkcalib("extract --dataset " + Path("m") + " --out " + Path("c.yaml"));
  EXPECT_EQ(extract.exit_code, 0) << extract.err;
  EXPECT_NE(extract.out.find("(5 of 5 poses)"), std::string::npos) << extract.out;
}

TEST_F(ImportCommand, PosesAtPicksTheNearestFrameAndTheScansAroundIt) {
  if (!HavePythonRosbag()) GTEST_SKIP() << "python3-rosbag / python3-sensor-msgs absent";
  const std::string bag = WriteBag("a.bag", "--frames 4 --scans 3");
  // Poses 1 and 3 start at 3.5 s and 10.5 s from the first message.
  const CommandRun run = Lkcalib("import --bag " + bag +
                                 " --depth-topic /camera/depth/image_raw --poses-at 3.6,10.55"
                                 " --out " +
                                 Path("d"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("laser 3 scans"), std::string::npos) << run.out;
  ExpectSameCapture(source_, Path("d"), {1, 3});
  const CommandRun missing = Lkcalib("import --bag " + bag +
                                     " --depth-topic /camera/depth/image_raw --poses-at 30"
                                     " --out " +
                                     Path("e"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("poses_at[0] = 30"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(Path("e")));
}

TEST_F(ImportCommand, McapFixturesImportAsTheSimulatedCapture) {
  struct Case {
    const char* file;
    std::vector<int> poses;
  };
  for (const Case& c :
       {Case{"capture_zstd.mcap", {0, 1, 2, 3, 4}}, Case{"capture_lz4.mcap", {0, 1}},
        Case{"capture_chunks_unindexed.mcap", {0, 1}}, Case{"capture_unchunked.mcap", {0, 1}}}) {
    SCOPED_TRACE(c.file);
    const std::string out = Path(c.file + std::string(".ds"));
    const CommandRun run = Lkcalib("import --mcap " + kSource + "/tests/data/mcap/" + c.file +
                                   " --depth-topic /camera/depth/image_raw --out " + out);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    ExpectSameCapture(source_, out, c.poses);
  }
}

// The same capture as a rosbag2 sqlite3 bag (split in two files, each message zstd-compressed,
// written by Python's sqlite3 from the MCAP's CDR: tests/data/rosbag2/make_db3_fixtures.py)
// imports to the MCAP's dataset file for file: only the manifest's source line differs.
TEST_F(ImportCommand, ASqliteBagImportsAsItsMcapDoes) {
  const CommandRun db3 = Lkcalib("import --db3 " + kSource + "/tests/data/rosbag2/capture" +
                                 " --depth-topic /camera/depth/image_raw --out " + Path("db3"));
  ASSERT_EQ(db3.exit_code, 0) << db3.err;
  ExpectSameCapture(source_, Path("db3"), {0, 1});
  const CommandRun mcap =
      Lkcalib("import --mcap " + kSource + "/tests/data/mcap/capture_unchunked.mcap" +
              " --depth-topic /camera/depth/image_raw --out " + Path("mcap"));
  ASSERT_EQ(mcap.exit_code, 0) << mcap.err;
  for (const auto& entry : fs::recursive_directory_iterator(Path("mcap"))) {
    if (!entry.is_regular_file()) continue;
    const fs::path relative = fs::relative(entry.path(), Path("mcap"));
    std::string a = lkcalib::testing::Slurp(entry.path().string());
    std::string b = lkcalib::testing::Slurp((fs::path(Path("db3")) / relative).string());
    if (relative == "dataset.yaml") {
      a = a.substr(a.find('\n', a.find("source:")));
      b = b.substr(b.find('\n', b.find("source:")));
    }
    EXPECT_EQ(a, b) << relative;
  }
  // rosbag2's own test bags hold no sensor messages: the import says so and lists them.
  const std::string talker = kReal + "rosbag2_sqlite3/talker.db3";
  if (!fs::exists(talker)) GTEST_SKIP() << talker << " absent";
  const CommandRun real = Lkcalib("import --db3 " + talker + " --out " + Path("talker"));
  EXPECT_EQ(real.exit_code, 2);
  EXPECT_NE(real.err.find("the recording has /rosout (rcl_interfaces/Log), /parameter_events "
                          "(rcl_interfaces/ParameterEvent), /topic (std_msgs/String)"),
            std::string::npos)
      << real.err;
  EXPECT_FALSE(fs::exists(Path("talker")));
}

TEST_F(ImportCommand, TopicsAreChosenByTypeOrNamedAndAWrongNameListsThem) {
  const std::string mcap = kSource + "/tests/data/mcap/capture_lz4.mcap";
  // Two Image topics: the depth one must be named.
  CommandRun run = Lkcalib("import --mcap " + mcap + " --out " + Path("a"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("depth topic: expected one sensor_msgs/Image topic, found 2"),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("/camera/rgb/image_raw (sensor_msgs/Image)"), std::string::npos);
  run = Lkcalib("import --mcap " + mcap +
                " --depth-topic /camera/depth/image_raw --scan-topic "
                "/base_scan --out " +
                Path("a"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("scan topic /base_scan: no such topic; the recording has /scan"),
            std::string::npos)
      << run.err;
  // The colour image is not depth: named as depth, it is refused by its encoding.
  run =
      Lkcalib("import --mcap " + mcap + " --depth-topic /camera/rgb/image_raw --out " + Path("a"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(
      run.err.find("encoding: expected 16UC1 (mm) or 32FC1 (m) depth (REP-118), got \"rgb8\""),
      std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(Path("a")));
}

TEST_F(ImportCommand, BadInputExitsTwoOnOneLineAndLeavesWhatWasThere) {
  // An output folder that holds something is never written into.
  fs::create_directories(Path("taken"));
  std::ofstream(Path("taken/dataset.yaml")) << "mine\n";
  const std::string mcap = kSource + "/tests/data/mcap/capture_lz4.mcap";
  CommandRun run = Lkcalib("import --mcap " + mcap +
                           " --depth-topic /camera/depth/image_raw"
                           " --out " +
                           Path("taken"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("expected a new or empty folder"), std::string::npos) << run.err;
  EXPECT_EQ(lkcalib::Slurp(Path("taken/dataset.yaml")), "mine\n");
  // A truncated MCAP and a truncated bag: the file and the byte.
  std::ifstream in(mcap, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(Path("cut.mcap"), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  run = Lkcalib("import --mcap " + Path("cut.mcap") +
                " --depth-topic /camera/depth/image_raw"
                " --out " +
                Path("b"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(Path("cut.mcap") + ": "), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("byte"), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  if (HavePythonRosbag()) {
    const std::string bag = WriteBag("whole.bag", "--frames 1 --scans 1");
    std::ifstream bag_in(bag, std::ios::binary);
    std::string bag_bytes((std::istreambuf_iterator<char>(bag_in)), {});
    for (size_t cut : {size_t{20}, bag_bytes.size() / 2, bag_bytes.size() - 10}) {
      std::ofstream(Path("cut.bag"), std::ios::binary) << bag_bytes.substr(0, cut);
      run = Lkcalib("import --bag " + Path("cut.bag") + " --out " + Path("b"));
      EXPECT_EQ(run.exit_code, 2) << cut;
      EXPECT_EQ(run.err.rfind("lkcalib: " + Path("cut.bag") + ": byte ", 0), 0u) << run.err;
      EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    }
  }
  EXPECT_FALSE(fs::exists(Path("b")));
  run = Lkcalib("import --mcap " + mcap + " --bag x.bag --out " + Path("b"));
  EXPECT_EQ(run.exit_code, 2);
}

// A TUM RGB-D folder (depth at 5000 per metre) and a `rostopic echo -p` laser CSV of the
// same clock, made from the simulated capture: paired by time, every value kept.
TEST_F(ImportCommand, TumDepthAndARostopicLaserCsvPairByTime) {
  const Dataset source = lkcalib::ReadDataset(source_);
  fs::create_directories(Path("tum/depth"));
  std::ofstream list(Path("tum/depth.txt"));
  list << "# depth maps\n# file: 'lkcalib test'\n# timestamp filename\n";
  std::ofstream csv(Path("scan.csv"));
  csv << "%time,field.header.seq,field.header.stamp,field.header.frame_id,field.angle_min,"
         "field.angle_max,field.angle_increment,field.time_increment,field.scan_time,"
         "field.range_min,field.range_max";
  for (int i = 0; i < source.Laser().laser.beams; ++i) csv << ",field.ranges" << i;
  csv << "\n";
  for (size_t k = 0; k < source.poses.size(); ++k) {
    const auto depth =
        lkcalib::ReadDepthPng(source.Path(source.poses[k].File("depth")), source.Depth().depth);
    std::vector<std::uint16_t> tum(depth.values.size());
    for (size_t i = 0; i < tum.size(); ++i)
      tum[i] = static_cast<std::uint16_t>(std::min(65535, depth.values[i] * 5));
    const double t = 1305031102.0 + 4.0 * static_cast<double>(k);
    for (int frame = 0; frame < 2; ++frame) {
      char name[64];
      std::snprintf(name, sizeof(name), "depth/%.6f.png", t + frame / 30.0);
      lkcalib::WritePng16(Path("tum/") + name, depth.width, depth.height, tum);
      list << std::fixed << std::setprecision(6) << t + frame / 30.0 << " " << name << "\n";
    }
    const auto scan =
        lkcalib::ReadLaserCsv(source.Path(source.poses[k].File("laser")), source.Laser().laser);
    const long long ns = static_cast<long long>(std::llround((t + 0.02) * 1e9));
    csv << ns << "," << k << "," << ns << ",laser," << std::setprecision(17)
        << source.Laser().laser.angle_min << ",0," << source.Laser().laser.angle_increment
        << ",0,0.1," << source.Laser().laser.range_min << "," << source.Laser().laser.range_max;
    for (const auto& r : scan.ranges) {
      csv << ",";
      if (r)
        csv << *r;
      else
        csv << "inf";
    }
    csv << "\n";
  }
  list.close();
  csv.close();
  const CommandRun run =
      Lkcalib("import --tum " + Path("tum") + " --laser-csv " + Path("scan.csv") +
              " --intrinsics 575.8157,575.8157,314.5,235.5 --out " + Path("d"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Dataset imported = lkcalib::ReadDataset(Path("d"));
  ASSERT_EQ(imported.poses.size(), 5u);
  EXPECT_DOUBLE_EQ(imported.Depth().depth.depth_scale, 0.0002);
  for (size_t k = 0; k < 5; ++k) {
    const auto a =
        lkcalib::ReadDepthPng(source.Path(source.poses[k].File("depth")), source.Depth().depth);
    const auto b = lkcalib::ReadDepthPng(imported.Path(imported.poses[k].File("depth")),
                                         imported.Depth().depth);
    for (size_t i = 0; i < a.values.size(); i += 97)
      ASSERT_EQ(b.values[i], std::min(65535, a.values[i] * 5));
    const auto la =
        lkcalib::ReadLaserCsv(source.Path(source.poses[k].File("laser")), source.Laser().laser);
    const auto lb = lkcalib::ReadLaserCsv(imported.Path(imported.poses[k].File("laser")),
                                          imported.Laser().laser);
    for (size_t i = 0; i < la.ranges.size(); ++i) {
      ASSERT_EQ(la.ranges[i].has_value(), lb.ranges[i].has_value());
      if (la.ranges[i]) ASSERT_NEAR(*la.ranges[i], *lb.ranges[i], 1e-12);
    }
  }
  const CommandRun extract = Lkcalib("extract --dataset " + Path("d") + " --out " + Path("c.yaml"));
  EXPECT_EQ(extract.exit_code, 0) << extract.err;
}

TEST_F(ImportCommand, TheSharedSickLaserCsvImports) {
  const std::string folder = kReal + "sick_tim561_laserscan_csv/";
  if (!fs::exists(folder + "scan0.txt")) GTEST_SKIP() << folder << " absent";
  std::string files;
  for (int k = 0; k < 23; ++k) files += " " + folder + "scan" + std::to_string(k) + ".txt";
  const CommandRun run = Lkcalib("import --laser-csv" + files + " --out " + Path("d"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Dataset imported = lkcalib::ReadDataset(Path("d"));
  EXPECT_EQ(imported.Find(lkcalib::StreamKind::kDepth), nullptr);
  ASSERT_EQ(imported.poses.size(), 23u);  // one static pose a file
  EXPECT_EQ(imported.Laser().laser.beams, 542);
  EXPECT_NEAR(imported.Laser().laser.angle_min, -1.5708758831, 1e-9);
  EXPECT_NEAR(imported.Laser().laser.angle_increment, 0.00581718, 1e-7);
  EXPECT_NE(run.out.find("laser 30 scans"), std::string::npos) << run.out;
  // Every scan of a pose is kept, and laser-noise measures the TiM561's random error on it.
  const CommandRun noise = Lkcalib("laser-noise --dataset " + Path("d") + " --pose 0");
  ASSERT_EQ(noise.exit_code, 0) << noise.err;
  EXPECT_NE(noise.out.find("30 scans; static span 0..29"), std::string::npos) << noise.out;
  // The per-beam median of the 30 rows of scan0.txt, beam 100, from the file itself.
  std::ifstream in(folder + "scan0.txt");
  std::string line;
  std::getline(in, line);
  std::vector<double> beam;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream stream(line);
    std::string field;
    while (std::getline(stream, field, ',')) fields.push_back(field);
    const double r = std::stod(fields[11 + 100]);
    if (std::isfinite(r) && r >= 0.05 && r <= 10.0) beam.push_back(r);
  }
  std::sort(beam.begin(), beam.end());
  const double median = beam.size() % 2 ? beam[beam.size() / 2]
                                        : 0.5 * (beam[beam.size() / 2 - 1] + beam[beam.size() / 2]);
  const auto scan =
      lkcalib::ReadLaserCsv(imported.Path(imported.poses[0].File("laser")), imported.Laser().laser);
  ASSERT_TRUE(scan.ranges[100]);
  EXPECT_NEAR(*scan.ranges[100], median, 1e-12);
  // Laser only: extract says there is nothing to pair rather than crash.
  const CommandRun extract = Lkcalib("extract --dataset " + Path("d") + " --out " + Path("c.yaml"));
  EXPECT_EQ(extract.exit_code, 2) << extract.err;
}

TEST_F(ImportCommand, TheSharedAcfrPcdScansImport) {
  const std::string folder = kReal + "acfr_2d_lidar_camera/lasers";
  if (!fs::exists(folder)) GTEST_SKIP() << folder << " absent";
  const CommandRun run = Lkcalib("import --pcd " + folder + " --out " + Path("d"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Dataset imported = lkcalib::ReadDataset(Path("d"));
  ASSERT_EQ(imported.poses.size(), 5u);
  // About 0.71 degrees a step, the full circle (README of the data).
  EXPECT_NEAR(imported.Laser().laser.angle_increment * 180.0 / M_PI, 0.71, 0.01);
  EXPECT_NEAR(imported.Laser().laser.beams * imported.Laser().laser.angle_increment, 2.0 * M_PI,
              0.05);
  for (const auto& pose : imported.poses) {
    const auto scan =
        lkcalib::ReadLaserCsv(imported.Path(pose.File("laser")), imported.Laser().laser);
    int valid = 0;
    for (const auto& r : scan.ranges) valid += r.has_value();
    EXPECT_GT(valid, 300);  // about 506 points a scan, about 140 of them missing
    EXPECT_LT(valid, 420);
  }
}

}  // namespace
