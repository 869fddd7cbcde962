// End-to-end runs of `lkcalib simulate`, `extract` and `experiment`: the happy path and
// the one-line exit-2 errors for bad input.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/cli_test_fixture.h"
#include "lkcalib/geometry/transform_error.h"
#include "lkcalib/io/dataset.h"

namespace {

namespace fs = std::filesystem;

using lkcalib::CommandRun;
using lkcalib::Slurp;

class PipelineCommands : public lkcalib::CliTest {
 protected:
  // A small simulated dataset (6 poses of the modified target).
  void Simulate(const std::string& folder) const {
    std::ofstream(Path("sim.yaml")) << "format: lkcalib-sim/1\nbase: " << LKCALIB_SOURCE_DIR
                                    << "/experiments/sim/paper_modified.yaml\nposes: 6\n";
    ASSERT_EQ(Lkcalib("simulate --config " + Path("sim.yaml") + " --out " + folder).exit_code, 0);
  }
};

// The ideal-unit chessboard capture of the paper experiment, end to end through the CLI:
// the calibration must land near the simulator's ground truth, not merely exit 0.
TEST_F(PipelineCommands, SimulateExtractCalibrateRecoversTheGroundTruth) {
  const std::string config =
      std::string(LKCALIB_SOURCE_DIR) + "/experiments/sim/paper_chessboard.yaml";
  ASSERT_EQ(Lkcalib("simulate --config " + config + " --out " + Path("ds")).exit_code, 0);
  const CommandRun extract =
      Lkcalib("extract --dataset " + Path("ds") + " --out " + Path("c.yaml"));
  ASSERT_EQ(extract.exit_code, 0) << extract.err;
  EXPECT_NE(extract.out.find("wrote"), std::string::npos);
  const CommandRun calibrate =
      Lkcalib("calibrate --correspondences " + Path("c.yaml") + " --output " + Path("cal.yaml"));
  ASSERT_EQ(calibrate.exit_code, 0) << calibrate.err;

  const lkcalib::Dataset dataset = lkcalib::ReadDataset(Path("ds"));
  ASSERT_TRUE(dataset.depth_from_laser.has_value());
  const YAML::Node rt = YAML::LoadFile(Path("cal.yaml"))["methods"]["rt"];
  const std::vector<double> r = rt["R"].as<std::vector<double>>();
  const std::vector<double> t = rt["t"].as<std::vector<double>>();
  lkcalib::RigidTransform estimate;
  estimate.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data());
  estimate.translation = Eigen::Vector3d(t[0], t[1], t[2]);
  const lkcalib::TransformError error = lkcalib::ErrorBetween(estimate, *dataset.depth_from_laser);
  EXPECT_LT(error.rotation_deg(), 3.0);
  EXPECT_LT(error.translation_m, 0.05);
}

TEST_F(PipelineCommands, MalformedLaserCsvExits2NamingFileAndLine) {
  Simulate(Path("ds"));
  std::string csv = Slurp(Path("ds/laser/002.csv"));
  const size_t line = csv.find("\n10,");
  const size_t end = csv.find('\n', line + 1);
  csv.replace(line + 1, end - line - 1, "10,-2.0,nan,");
  std::ofstream(Path("ds/laser/002.csv")) << csv;
  std::ofstream(Path("c.yaml")) << "old\n";
  const CommandRun run = Lkcalib("extract --dataset " + Path("ds") + " --out " + Path("c.yaml"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("laser/002.csv: line 12: range: expected a finite number"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(Slurp(Path("c.yaml")), "old\n");
}

TEST_F(PipelineCommands, MissingManifestKeyExits2) {
  Simulate(Path("ds"));
  std::string manifest = Slurp(Path("ds/dataset.yaml"));
  manifest.replace(manifest.find("depth_scale: 0.001"), 18, "scale: 0.001");
  std::ofstream(Path("ds/dataset.yaml")) << manifest;
  const CommandRun run = Lkcalib("extract --dataset " + Path("ds") + " --out " + Path("c.yaml"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("dataset.yaml: depth_camera.depth_scale: missing key"), std::string::npos)
      << run.err;
}

TEST_F(PipelineCommands, BadSimulationConfigExits2AndWritesNothing) {
  std::ofstream(Path("bad.yaml")) << "format: lkcalib-sim/1\nlaser: {beams: -3}\n";
  const CommandRun run =
      Lkcalib("simulate --config " + Path("bad.yaml") + " --out " + Path("never"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("bad.yaml"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(Path("never")));
}

TEST_F(PipelineCommands, BadExperimentConfigExits2) {
  std::ofstream(Path("e.yaml"))
      << "format: lkcalib-experiment/1\ntargets:\n  - name: a\n    simulate: x.yaml\n"
         "table3: [a, b]\n";
  const CommandRun run = Lkcalib("experiment " + Path("e.yaml") + " --out " + Path("out"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("e.yaml: table3: expected names listed in targets, got 'b'"),
            std::string::npos)
      << run.err;
}

TEST_F(PipelineCommands, HelpOnEveryPipelineSubcommand) {
  for (const char* sub : {"simulate", "extract", "experiment"}) {
    const CommandRun run = Lkcalib(std::string(sub) + " --help");
    EXPECT_EQ(run.exit_code, 0) << sub;
    EXPECT_NE(run.out.find("--"), std::string::npos) << sub;
  }
}

}  // namespace
