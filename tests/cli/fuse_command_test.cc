// `lkcalib fuse` on a simulated capture with its true calibration: every fused range is
// the nearer of the laser's and the depth's, a height band that holds nothing gives the
// laser's scan back, and bad input exits 2 without writing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/cli_test_fixture.h"
#include "lkcalib/common/format.h"
#include "lkcalib/io/dataset.h"
#include "lkcalib/io/depth_unit_file.h"

namespace {

namespace fs = std::filesystem;
using lkcalib::CommandRun;

class FuseCommand : public lkcalib::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    ASSERT_EQ(Lkcalib("simulate --config " + std::string(LKCALIB_SOURCE_DIR) +
                      "/tests/data/mcap/sim.yaml --out " + Path("ds"))
                  .exit_code,
              0);
    const lkcalib::Dataset dataset = lkcalib::ReadDataset(Path("ds"));
    const auto& truth = *dataset.depth_from_laser;
    std::ofstream calibration(Path("truth.yaml"));
    calibration << "format: lkcalib-calibration/1\nmethods:\n  rt:\n    R: [";
    for (int k = 0; k < 9; ++k)
      calibration << (k ? ", " : "") << lkcalib::RoundTrip(truth.rotation(k / 3, k % 3));
    calibration << "]\n    t: [" << lkcalib::RoundTrip(truth.translation.x()) << ", "
                << lkcalib::RoundTrip(truth.translation.y()) << ", "
                << lkcalib::RoundTrip(truth.translation.z()) << "]\n";
  }

  // fused/NNN.csv as (range or -1, source) per beam.
  std::vector<std::pair<double, std::string>> ReadFused(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "index,angle,range,source");
    std::vector<std::pair<double, std::string>> rows;
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::stringstream stream(line);
      std::string field;
      while (std::getline(stream, field, ',')) f.push_back(field);
      if (!line.empty() && line.back() == ',') f.emplace_back();
      EXPECT_EQ(f.size(), 4u) << line;
      EXPECT_FALSE(f[2].empty()) << line;  // a number, or inf where nothing returns
      EXPECT_EQ(f[2] == "inf", f[3].empty()) << line;
      rows.emplace_back(f[2] == "inf" ? -1.0 : std::stod(f[2]), f[3]);
    }
    return rows;
  }
};

TEST_F(FuseCommand, EveryBeamIsTheNearerSensorAndAnEmptyBandGivesTheLaserBack) {
  CommandRun run = Lkcalib("fuse --dataset " + Path("ds") + " --calibration " + Path("truth.yaml") +
                           " --min-height -0.2 --max-height 0.8 --out " + Path("f"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const lkcalib::Dataset dataset = lkcalib::ReadDataset(Path("ds"));
  int from_depth = 0;
  for (const auto& pose : dataset.poses) {
    const auto laser =
        lkcalib::ReadLaserCsv(dataset.Path(pose.File("laser")), dataset.Laser().laser);
    char name[32];
    std::snprintf(name, sizeof(name), "f/fused/%03d.csv", pose.id);
    const auto fused = ReadFused(Path(name));
    ASSERT_EQ(fused.size(), laser.ranges.size());
    for (size_t i = 0; i < fused.size(); ++i) {
      if (laser.ranges[i]) {
        ASSERT_LE(fused[i].first, *laser.ranges[i] + 1e-12) << i;
        ASSERT_GE(fused[i].first, 0.0) << i;
      }
      if (fused[i].second == "laser") ASSERT_DOUBLE_EQ(fused[i].first, *laser.ranges[i]);
      from_depth += fused[i].second == "depth";
    }
  }
  EXPECT_GT(from_depth, 50);  // the tilted board above and below the scan plane is nearer
  // A band 1 cm either side of the scan plane: on the target's beams the board is where
  // the laser says, within the laser's crenels (about 5 cm).
  run = Lkcalib("fuse --dataset " + Path("ds") + " --calibration " + Path("truth.yaml") +
                " --min-height -0.01 --max-height 0.01 --out " + Path("thin"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const auto& pose : dataset.poses) {
    const auto laser =
        lkcalib::ReadLaserCsv(dataset.Path(pose.File("laser")), dataset.Laser().laser);
    char name[32];
    std::snprintf(name, sizeof(name), "thin/fused/%03d.csv", pose.id);
    const auto fused = ReadFused(Path(name));
    const auto [first, last] = pose.ground_truth->laser_beams;
    for (int i = first + 3; i <= last - 3; ++i) {
      if (laser.ranges[i]) EXPECT_NEAR(fused[i].first, *laser.ranges[i], 0.08) << i;
    }
  }
  // A band above everything the camera sees: the laser's scan, unchanged.
  run = Lkcalib("fuse --dataset " + Path("ds") + " --calibration " + Path("truth.yaml") +
                " --min-height 20 --max-height 21 --out " + Path("g"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto laser =
      lkcalib::ReadLaserCsv(dataset.Path(dataset.poses[0].File("laser")), dataset.Laser().laser);
  const auto fused = ReadFused(Path("g/fused/000.csv"));
  for (size_t i = 0; i < fused.size(); ++i) {
    ASSERT_EQ(fused[i].second, laser.ranges[i] ? "laser" : "") << i;
  }
}

// By hand what the fusion experiment did: simulate the table scenario, fuse it with the
// committed calibration's rt. The same fused scan as results/fusion/, byte for byte, and
// both pictures written as RGB PNGs of their size.
TEST_F(FuseCommand, SimulateThenFuseGivesTheExperimentsFusedScanAndItsPictures) {
  const std::string source = LKCALIB_SOURCE_DIR;
  ASSERT_EQ(Lkcalib("simulate --config " + source + "/experiments/fusion/table.yaml --out " +
                    Path("table"))
                .exit_code,
            0);
  CommandRun run = Lkcalib("fuse --dataset " + Path("table") + " --calibration " + source +
                           "/results/fusion/calibration.yaml --method rt --min-height -0.40 "
                           "--max-height 0.55 --range-min 0.2 --range-max 5.6 --out " +
                           Path("fused"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto slurp = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  };
  EXPECT_EQ(slurp(Path("fused/fused/000.csv")),
            slurp(source + "/results/fusion/table/rt/fused/000.csv"));
  for (const char* picture : {"fused/000.png", "overlay/000.png"}) {
    const std::string png = slurp(Path(std::string("fused/") + picture));
    ASSERT_GT(png.size(), 33u) << picture;
    EXPECT_EQ(png.substr(1, 3), "PNG") << picture;
    // IHDR: width, height (big-endian), bit depth 8, colour type 2 (RGB).
    auto be32 = [&](size_t at) {
      return (static_cast<unsigned char>(png[at]) << 24) |
             (static_cast<unsigned char>(png[at + 1]) << 16) |
             (static_cast<unsigned char>(png[at + 2]) << 8) |
             static_cast<unsigned char>(png[at + 3]);
    };
    const bool map = std::string(picture) == "fused/000.png";
    EXPECT_EQ(be32(16), map ? 800u : 640u) << picture;
    EXPECT_EQ(be32(20), map ? 800u : 480u) << picture;
    EXPECT_EQ(png[24], 8) << picture;
    EXPECT_EQ(png[25], 2) << picture;
  }
  // The true obstacles are in the dataset, and the laser meets the depth surface.
  EXPECT_NE(run.out.find("laser points off the depth surface: median"), std::string::npos);
  // With the floor's RANSAC plane: found 45 cm below the laser, level; the table still there.
  run = Lkcalib("fuse --dataset " + Path("table") + " --calibration " + source +
                "/results/fusion/calibration.yaml --method rt --floor ransac --min-height -1 "
                "--max-height 0.55 --range-min 0.2 --range-max 5.6 --out " +
                Path("fused_floor"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("pose 0: floor 0.4"), std::string::npos) << run.out;
  EXPECT_EQ(slurp(Path("fused_floor/fused/000.csv")),
            slurp(source + "/results/fusion_floor/table/rt/fused/000.csv"));
}

TEST_F(FuseCommand, BadInputExitsTwoAndWritesNothing) {
  fs::create_directories(Path("taken"));
  std::ofstream(Path("taken/x")) << "mine";
  CommandRun run = Lkcalib("fuse --dataset " + Path("ds") + " --calibration " + Path("truth.yaml") +
                           " --out " + Path("taken"));
  EXPECT_EQ(run.exit_code, 2);
  run = Lkcalib("fuse --dataset " + Path("ds") + " --calibration " + Path("truth.yaml") +
                " --method beam --out " + Path("h"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("beam"), std::string::npos) << run.err;
  run = Lkcalib("fuse --dataset " + Path("ds") + " --calibration " + Path("truth.yaml") +
                " --min-height 1 --max-height 0 --out " + Path("h"));
  EXPECT_EQ(run.exit_code, 2);
  run = Lkcalib("fuse --dataset " + Path("ds") + " --calibration " + Path("truth.yaml") +
                " --floor magic --out " + Path("h"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--floor"), std::string::npos) << run.err;
  run = Lkcalib("fuse --dataset " + Path("ds") + " --calibration " + Path("truth.yaml") +
                " --floor ransac --floor-clearance -1 --out " + Path("h"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_FALSE(fs::exists(Path("h")));
}

}  // namespace

namespace {

// fuse --depth-unit converts each pose's raw disparity through the unit: with the capture's
// own nominal unit the fused scan is the one from the stored depth, byte for byte; with a unit
// whose depth is 3 % longer the depth points move away and the scan changes.
TEST_F(FuseCommand, TheDepthUnitConvertsTheRawFrames) {
  const std::string source = LKCALIB_SOURCE_DIR;
  std::ofstream(Path("sim.yaml")) << "format: lkcalib-sim/1\nbase: " << source
                                  << "/experiments/fusion/table.yaml\nwrite_raw_disparity: true\n";
  ASSERT_EQ(Lkcalib("simulate --config " + Path("sim.yaml") + " --out " + Path("table")).exit_code,
            0);
  const std::string fuse = "fuse --dataset " + Path("table") + " --calibration " + source +
                           "/results/fusion/calibration.yaml --method rt --min-height -0.40 "
                           "--max-height 0.55 --range-min 0.2 --range-max 5.6";
  ASSERT_EQ(Lkcalib(fuse + " --out " + Path("plain")).exit_code, 0);
  const lkcalib::Dataset dataset = lkcalib::ReadDataset(Path("table"));
  const lkcalib::DepthUnit nominal =
      lkcalib::DepthUnitOf(dataset.Find(lkcalib::StreamKind::kDepth)->depth);
  lkcalib::WriteDepthUnit(Path("nominal.yaml"), nominal);
  CommandRun run =
      Lkcalib(fuse + " --depth-unit " + Path("nominal.yaml") + " --out " + Path("with_unit"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(lkcalib::Slurp(Path("with_unit/fused/000.csv")),
            lkcalib::Slurp(Path("plain/fused/000.csv")));
  lkcalib::DepthUnit longer = nominal;
  longer.c0 /= 1.03;
  longer.c1 /= 1.03;
  lkcalib::WriteDepthUnit(Path("longer.yaml"), longer);
  run = Lkcalib(fuse + " --depth-unit " + Path("longer.yaml") + " --out " + Path("longer"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(lkcalib::Slurp(Path("longer/fused/000.csv")),
            lkcalib::Slurp(Path("plain/fused/000.csv")));
  // A capture without raw frames cannot be converted: one line naming the pose, exit 2.
  fs::copy(Path("table"), Path("no_raw"), fs::copy_options::recursive);
  const std::string manifest = lkcalib::Slurp(Path("no_raw/dataset.yaml"));
  std::string kept;
  std::istringstream lines(manifest);
  for (std::string line; std::getline(lines, line);)
    if (line.find("raw: {") == std::string::npos) kept += line + "\n";
  std::ofstream(Path("no_raw/dataset.yaml")) << kept;
  run = Lkcalib("fuse --dataset " + Path("no_raw") + " --calibration " + source +
                "/results/fusion/calibration.yaml --depth-unit " + Path("nominal.yaml") +
                " --out " + Path("none"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("pose 0: raw: expected the depth stream's raw disparity file"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(Path("none/fused")));
}

}  // namespace
