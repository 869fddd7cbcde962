// End-to-end runs of the `lkcalib` executable: exit codes, messages, files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "cli/cli_test_fixture.h"

namespace {

namespace fs = std::filesystem;

class CalibrateCommand : public lkcalib::CliTest {
 protected:
  // `lkcalib generate`'s correspondences (1 cm of range noise, no depth camera) in c.yaml;
  // its exit code.
  int GenerateCorrespondences() const {
    return Lkcalib("generate --range-noise 0.01 --seed 3 --output " + Path("c.yaml")).exit_code;
  }
  // `calibrate --methods all` on them, into cal.yaml.
  lkcalib::CommandRun CalibrateWithEveryMethod() const {
    return Lkcalib("calibrate --correspondences " + Path("c.yaml") + " --methods all --output " +
                   Path("cal.yaml"));
  }
};
using lkcalib::CommandRun;
using lkcalib::Slurp;

TEST_F(CalibrateCommand, GeneratedExampleCalibratesWithEveryMethod) {
  ASSERT_EQ(GenerateCorrespondences(), 0);
  const CommandRun run = CalibrateWithEveryMethod();
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("Mean  Orthog."), std::string::npos) << run.out;
  const std::string yaml = Slurp(Path("cal.yaml"));
  // Each method is a key of its own under `methods:` (two spaces in, a line of its own).
  for (const char* method : {"\n  linear:\n", "\n  t:\n", "\n  rt:\n", "\n  beam:\n",
                             "\n    covariance: [", "\nposes_used: ["}) {
    EXPECT_NE(yaml.find(method), std::string::npos) << method;
  }
  EXPECT_EQ(yaml.find("nan"), std::string::npos);
}

// Generated correspondences have no depth camera: "all" leaves rt-depth out with a note,
// asking for it by name is an error naming the missing block.
TEST_F(CalibrateCommand, RtDepthNeedsTheDepthCameraBlock) {
  ASSERT_EQ(GenerateCorrespondences(), 0);
  const CommandRun all = CalibrateWithEveryMethod();
  ASSERT_EQ(all.exit_code, 0) << all.err;
  EXPECT_NE(all.err.find("note: rt-depth skipped (--methods all)"), std::string::npos) << all.err;
  EXPECT_EQ(Slurp(Path("cal.yaml")).find("rt-depth"), std::string::npos);
  std::ofstream(Path("old.yaml")) << "old\n";
  const CommandRun named = Lkcalib("calibrate --correspondences " + Path("c.yaml") +
                                   " --methods rt,rt-depth --output " + Path("old.yaml"));
  EXPECT_EQ(named.exit_code, 2);
  EXPECT_NE(named.err.find("c.yaml: rt-depth: needs the depth camera's nominal intrinsics"),
            std::string::npos)
      << named.err;
  EXPECT_NE(named.err.find("depth_camera: {fx, fy, cx, cy, baseline}"), std::string::npos);
  EXPECT_EQ(Slurp(Path("old.yaml")), "old\n");
}

TEST_F(CalibrateCommand, ExportWritesEveryFormatAndRefusesBadInput) {
  ASSERT_EQ(GenerateCorrespondences(), 0);
  ASSERT_EQ(
      Lkcalib("calibrate --correspondences " + Path("c.yaml") + " --output " + Path("cal.yaml"))
          .exit_code,
      0);
  const CommandRun urdf = Lkcalib("export --calibration " + Path("cal.yaml") +
                                  " --format urdf --output " + Path("rig.urdf"));
  ASSERT_EQ(urdf.exit_code, 0) << urdf.err;
  EXPECT_NE(Slurp(Path("rig.urdf"))
                .find("<joint name=\"camera_depth_optical_frame_to_laser\" "
                      "type=\"fixed\">"),
            std::string::npos);
  const CommandRun yaml = Lkcalib("export --calibration " + Path("cal.yaml") +
                                  " --method beam --format yaml --inverse");
  ASSERT_EQ(yaml.exit_code, 0) << yaml.err;
  EXPECT_NE(yaml.out.find("parent_frame: laser\nchild_frame: camera_depth_optical_frame"),
            std::string::npos)
      << yaml.out;
  const CommandRun rt_yaml = Lkcalib("export --calibration " + Path("cal.yaml") + " --format yaml");
  EXPECT_NE(rt_yaml.out.find("covariance_order: [x, y, z, rot_x, rot_y, rot_z]"),
            std::string::npos);
  const CommandRun ros2 = Lkcalib("export --calibration " + Path("cal.yaml") + " --format ros2-tf");
  EXPECT_NE(ros2.out.find("ros2 run tf2_ros static_transform_publisher --x "), std::string::npos);
  const CommandRun format = Lkcalib("export --calibration " + Path("cal.yaml") + " --format sdf");
  EXPECT_EQ(format.exit_code, 2);
  EXPECT_NE(format.err.find("--format: expected urdf, ros1-tf, ros2-tf or yaml"),
            std::string::npos);
  const CommandRun method =
      Lkcalib("export --calibration " + Path("cal.yaml") + " --method rt-depth --format urdf");
  EXPECT_EQ(method.exit_code, 2);
  EXPECT_NE(method.err.find("cal.yaml: methods: --method asked for method 'rt-depth'"),
            std::string::npos)
      << method.err;
}

TEST_F(CalibrateCommand, SameInputGivesByteIdenticalOutput) {
  ASSERT_EQ(
      Lkcalib("generate --range-noise 0.01 --bad-poses 2 --poses 12 --output " + Path("c.yaml"))
          .exit_code,
      0);
  for (const char* name : {"a.yaml", "b.yaml"}) {
    ASSERT_EQ(Lkcalib("calibrate --reject-poses --correspondences " + Path("c.yaml") +
                      " --output " + Path(name))
                  .exit_code,
              0);
  }
  EXPECT_EQ(Slurp(Path("a.yaml")), Slurp(Path("b.yaml")));
}

TEST_F(CalibrateCommand, RejectPosesDropsTheBadOnes) {
  ASSERT_EQ(
      Lkcalib("generate --range-noise 0.01 --normal-noise 0.5 --poses 12 --bad-poses 2 --output " +
              Path("c.yaml"))
          .exit_code,
      0);
  const CommandRun run = Lkcalib("calibrate --reject-poses --correspondences " + Path("c.yaml") +
                                 " --output " + Path("cal.yaml"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(Slurp(Path("cal.yaml")).find("poses_rejected: [10, 11]"), std::string::npos);
  EXPECT_NE(run.out.find("pose rejection: threshold"), std::string::npos) << run.out;
}

TEST_F(CalibrateCommand, MalformedInputExits2AndKeepsTheOldOutput) {
  {
    std::ofstream bad(Path("bad.yaml"));
    bad << "format: lkcalib-correspondences/1\nposes:\n  - id: 3\n    plane: {normal: [0, 0, 1], "
           "distance: .nan}\n    laser_points: [[1, 0], [1, 1]]\n";
  }
  {
    std::ofstream old(Path("cal.yaml"));
    old << "previous calibration\n";
  }
  const CommandRun run =
      Lkcalib("calibrate --correspondences " + Path("bad.yaml") + " --output " + Path("cal.yaml"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("bad.yaml: pose 3: plane.distance: expected a finite number"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_EQ(Slurp(Path("cal.yaml")), "previous calibration\n");
}

TEST_F(CalibrateCommand, DegeneratePosesExit2NamingTheDirection) {
  // Normals all horizontal: the board only turns about the vertical axis.
  std::ofstream file(Path("flat.yaml"));
  file << "format: lkcalib-correspondences/1\nposes:\n";
  for (int j = 0; j < 6; ++j) {
    const double angle = -0.5 + 0.2 * j;
    file << "  - id: " << j << "\n    plane: {normal: [" << std::sin(angle) << ", 0, "
         << std::cos(angle)
         << "], distance: 2}\n    laser_points: [[2, -0.3], [2.1, 0], [2.2, 0.3]]\n";
  }
  file.close();
  const CommandRun run =
      Lkcalib("calibrate --correspondences " + Path("flat.yaml") + " --output " + Path("cal.yaml"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("do not span 3-D"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("[0.000, 1.000, 0.000]"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(Path("cal.yaml")));
}

TEST_F(CalibrateCommand, UsageErrorsExit2) {
  EXPECT_EQ(Lkcalib("calibrate --output x.yaml").exit_code, 2);  // missing --correspondences
  EXPECT_EQ(
      Lkcalib("calibrate --correspondences /nonexistent.yaml --output " + Path("x.yaml")).exit_code,
      2);
  EXPECT_EQ(Lkcalib("nosuchcommand").exit_code, 2);
  ASSERT_EQ(Lkcalib("generate --output " + Path("c.yaml")).exit_code, 0);
  const CommandRun run = Lkcalib("calibrate --methods rt,nope --correspondences " + Path("c.yaml") +
                                 " --output " + Path("x.yaml"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("'nope'"), std::string::npos);
}

TEST_F(CalibrateCommand, WithoutOutputPrintsTheReportAndWritesNothing) {
  ASSERT_EQ(Lkcalib("generate --range-noise 0.01 --output " + Path("c.yaml")).exit_code, 0);
  const auto before = std::distance(fs::directory_iterator(folder_), fs::directory_iterator());
  const CommandRun run =
      Lkcalib("calibrate --methods linear,rt --correspondences " + Path("c.yaml"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("Mean  Orthog."), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("wrote"), std::string::npos) << run.out;
  EXPECT_EQ(std::distance(fs::directory_iterator(folder_), fs::directory_iterator()), before);
}

TEST_F(CalibrateCommand, BinaryInputExits2WithOnePrintableLine) {
  {
    std::ofstream garbage(Path("garbage.yaml"), std::ios::binary);
    // Bytes a YAML parser stops on: a quoted scalar with an unknown escape, then junk.
    const unsigned char bytes[] = {'"', '\\', 0xD3, 0x01, 0x9C, 0xFF, '\n', 0x00, 0x1B, 0x80};
    garbage.write(reinterpret_cast<const char*>(bytes), sizeof(bytes));
  }
  const CommandRun run = Lkcalib("calibrate --correspondences " + Path("garbage.yaml"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  for (const char c : run.err.substr(0, run.err.size() - 1)) {
    EXPECT_TRUE(c >= 0x20 && c < 0x7F) << "unprintable byte " << int(static_cast<unsigned char>(c));
  }
  EXPECT_NE(run.err.find("garbage.yaml"), std::string::npos) << run.err;
}

TEST_F(CalibrateCommand, RobustLossIsReportedAndValidated) {
  ASSERT_EQ(Lkcalib("generate --range-noise 0.01 --output " + Path("c.yaml")).exit_code, 0);
  const CommandRun run = Lkcalib("calibrate --methods rt --loss cauchy:0.05 --correspondences " +
                                 Path("c.yaml") + " --output " + Path("cal.yaml"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(Slurp(Path("cal.yaml")).find("    loss: cauchy:0.05"), std::string::npos);
  const CommandRun bad = Lkcalib("calibrate --loss tukey:1 --correspondences " + Path("c.yaml"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--loss: expected 'none', 'huber:SCALE' or 'cauchy:SCALE'"),
            std::string::npos)
      << bad.err;
}

TEST_F(CalibrateCommand, VersionNamesTheGitRevision) {
  const CommandRun run = Lkcalib("--version");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.out.rfind("lkcalib 0.", 0), 0u) << run.out;
  EXPECT_NE(run.out.find("(git "), std::string::npos) << run.out;
}

// The help names every subcommand, and each subcommand's help every option the README
// documents for it (a renamed or dropped flag fails here, not in a user's script).
TEST_F(CalibrateCommand, HelpNamesEverySubcommandAndEveryDocumentedOption) {
  const CommandRun top = Lkcalib("--help");
  EXPECT_EQ(top.exit_code, 0);
  for (const char* sub : {"calibrate", "generate", "extract", "experiment", "import", "fuse",
                          "export", "record", "simulate", "sweep", "sweep-merge"}) {
    EXPECT_NE(top.out.find("\n  " + std::string(sub) + " "), std::string::npos) << sub;
  }
  const std::vector<std::pair<std::string, std::vector<std::string>>> documented = {
      {"calibrate",
       {"--correspondences", "--methods", "--reject-poses", "--threshold", "--seed",
        "--min-normal-spread", "--ipopt-limited-memory", "--loss", "--ground-truth", "--output"}},
      {"generate",
       {"--poses", "--points", "--range-noise", "--seed", "--output", "--ground-truth"}},
      {"export",
       {"--calibration", "--method", "--format", "--parent-frame", "--child-frame", "--inverse",
        "--output"}},
      {"fuse",
       {"--dataset", "--calibration", "--method", "--out", "--min-height", "--max-height",
        "--floor", "--floor-clearance"}},
      {"import",
       {"--bag", "--mcap", "--db3", "--tum", "--laser-csv", "--pcd", "--out", "--poses-at",
        "--pose-gap", "--baseline", "--intrinsics"}},
      {"record", {"--kinect", "--laser", "--poses", "--average", "--trigger", "--out"}}};
  for (const auto& [sub, options] : documented) {
    const CommandRun run = Lkcalib(sub + " --help");
    EXPECT_EQ(run.exit_code, 0) << sub;
    for (const std::string& option : options)
      EXPECT_NE(run.out.find("  " + option + " "), std::string::npos) << sub << " " << option;
  }
  EXPECT_NE(Lkcalib("calibrate --no-such-flag").exit_code, 0);
}

}  // namespace
