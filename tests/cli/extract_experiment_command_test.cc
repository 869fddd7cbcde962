// End-to-end runs of `lkcalib simulate`, `extract` and `experiment`: the happy path and
// the one-line exit-2 errors for bad input.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "cli/cli_test_fixture.h"
#include "lkcalib/geometry/transform_error.h"
#include "lkcalib/io/dataset.h"
#include "lkcalib/io/depth_unit_file.h"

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

lkcalib::RigidTransform TransformOf(const YAML::Node& method) {
  const std::vector<double> r = method["R"].as<std::vector<double>>();
  const std::vector<double> t = method["t"].as<std::vector<double>>();
  lkcalib::RigidTransform transform;
  transform.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data());
  transform.translation = Eigen::Vector3d(t[0], t[1], t[2]);
  return transform;
}

// A Kinect whose own calibration is off (focal 583.3 px, disparity offset -0.31 px: a unit
// used nowhere else in the repository), through the CLI: rt-depth finds the unit and an
// extrinsic rt misses; extract --depth-correction applies it, after which plain rt agrees.
TEST_F(PipelineCommands, RtDepthFindsTheUnitAndExtractAppliesIt) {
  std::ofstream(Path("sim.yaml"))
      << "format: lkcalib-sim/1\nbase: " << LKCALIB_SOURCE_DIR
      << "/experiments/sim/paper_modified.yaml\nseed: 77\n"
      << "depth_camera: {unit_fx: 583.3, unit_fy: 583.3, unit_disparity_offset_px: -0.31}\n";
  ASSERT_EQ(Lkcalib("simulate --config " + Path("sim.yaml") + " --out " + Path("ds")).exit_code, 0);
  ASSERT_EQ(Lkcalib("extract --dataset " + Path("ds") + " --out " + Path("c.yaml")).exit_code, 0);
  const CommandRun calibrate = Lkcalib("calibrate --correspondences " + Path("c.yaml") +
                                       " --methods rt,rt-depth --output " + Path("cal.yaml"));
  ASSERT_EQ(calibrate.exit_code, 0) << calibrate.err;
  EXPECT_NE(calibrate.out.find("depth_correction: scale "), std::string::npos) << calibrate.out;
  const lkcalib::Dataset dataset = lkcalib::ReadDataset(Path("ds"));
  const YAML::Node methods = YAML::LoadFile(Path("cal.yaml"))["methods"];
  const YAML::Node unit = methods["rt-depth"]["depth_correction"];
  ASSERT_TRUE(unit.IsMap());
  EXPECT_NEAR(unit["scale"].as<double>(), 583.3 / 575.8157, 0.01 * 583.3 / 575.8157);
  EXPECT_NEAR(unit["disparity_offset_px"].as<double>(), -0.31, 0.1);
  EXPECT_GT(unit["std_dev"]["scale"].as<double>(), 0.0);
  EXPECT_EQ(unit["covariance"].size(), 64u);
  const lkcalib::TransformError rt_error =
      lkcalib::ErrorBetween(TransformOf(methods["rt"]), *dataset.depth_from_laser);
  const lkcalib::TransformError depth_error =
      lkcalib::ErrorBetween(TransformOf(methods["rt-depth"]), *dataset.depth_from_laser);
  EXPECT_LT(depth_error.translation_mm(), 15.0);
  EXPECT_LT(depth_error.rotation_deg(), 0.6);
  EXPECT_GT(rt_error.translation_mm(), 3 * depth_error.translation_mm());

  const CommandRun corrected = Lkcalib("extract --dataset " + Path("ds") + " --depth-correction " +
                                       Path("cal.yaml") + " --out " + Path("c2.yaml"));
  ASSERT_EQ(corrected.exit_code, 0) << corrected.err;
  EXPECT_NE(corrected.out.find("depth correction from"), std::string::npos);
  const YAML::Node block = YAML::LoadFile(Path("c2.yaml"))["depth_camera"];
  EXPECT_NEAR(block["fx"].as<double>(), 575.8157 * unit["scale"].as<double>(), 1e-6);
  ASSERT_EQ(Lkcalib("calibrate --correspondences " + Path("c2.yaml") + " --methods rt --output " +
                    Path("cal2.yaml"))
                .exit_code,
            0);
  const lkcalib::TransformError after = lkcalib::ErrorBetween(
      TransformOf(YAML::LoadFile(Path("cal2.yaml"))["methods"]["rt"]), *dataset.depth_from_laser);
  EXPECT_LT(after.translation_mm(), depth_error.translation_mm() + 3.0);
  EXPECT_LT(after.rotation_deg(), depth_error.rotation_deg() + 0.1);

  // rt-depth's unit as a depth unit file (calibrate --depth-unit-out): the nominal unit the
  // capture's depth was made with, corrected; its depth of the raw value the simulated unit
  // reads of a wall at 1, 2 and 3 m is the wall's, and its focal length the unit's.
  lkcalib::WriteDepthUnit(Path("nominal_unit.yaml"),
                          lkcalib::DepthUnitOf(dataset.Find(lkcalib::StreamKind::kDepth)->depth));
  const CommandRun with_unit = Lkcalib(
      "calibrate --correspondences " + Path("c.yaml") + " --methods rt-depth --depth-unit " +
      Path("nominal_unit.yaml") + " --depth-unit-out " + Path("unit.yaml"));
  ASSERT_EQ(with_unit.exit_code, 0) << with_unit.err;
  EXPECT_NE(with_unit.out.find("wrote " + Path("unit.yaml")), std::string::npos);
  const lkcalib::DepthUnit found = lkcalib::ReadDepthUnit(Path("unit.yaml"));
  EXPECT_NEAR(found.camera.fx, 583.3, 0.01 * 583.3);
  const lkcalib::DepthUnit nominal_unit = lkcalib::ReadDepthUnit(Path("nominal_unit.yaml"));
  for (const double z : {1.0, 2.0, 3.0}) {
    // The simulated unit: d = b f_u / z - 0.31 px, 8 raw units a pixel.
    const double disparity = 0.075 * 583.3 / z - 0.31;
    const double raw = nominal_unit.RawOf(0.075 * 575.8157 / disparity);
    EXPECT_NEAR(1.0 / (found.c1 * raw + found.c0), z, 0.01 * z) << z;
  }
  // Without --depth-unit, or with only rt, it is refused and nothing is written.
  const CommandRun no_unit = Lkcalib("calibrate --correspondences " + Path("c.yaml") +
                                     " --methods rt-depth --depth-unit-out " + Path("u2.yaml"));
  EXPECT_EQ(no_unit.exit_code, 2);
  EXPECT_NE(no_unit.err.find("--depth-unit-out: expected --depth-unit"), std::string::npos);
  const CommandRun only_rt =
      Lkcalib("calibrate --correspondences " + Path("c.yaml") + " --methods rt --depth-unit " +
              Path("nominal_unit.yaml") + " --depth-unit-out " + Path("u2.yaml"));
  EXPECT_EQ(only_rt.exit_code, 2);
  EXPECT_NE(only_rt.err.find("nothing estimated the unit"), std::string::npos) << only_rt.err;
  EXPECT_FALSE(std::filesystem::exists(Path("u2.yaml")));

  // A method without a correction, and a dataset of other nominal constants, are refused.
  std::ofstream(Path("c3.yaml")) << "old\n";
  const CommandRun wrong_method =
      Lkcalib("extract --dataset " + Path("ds") + " --depth-correction " + Path("cal.yaml") +
              " --depth-correction-method rt --out " + Path("c3.yaml"));
  EXPECT_EQ(wrong_method.exit_code, 2);
  EXPECT_NE(wrong_method.err.find("cal.yaml: methods.rt.depth_correction: missing"),
            std::string::npos)
      << wrong_method.err;
  std::string manifest = Slurp(Path("ds/dataset.yaml"));
  const size_t baseline = manifest.find("baseline: ");
  manifest.replace(baseline, manifest.find(',', baseline) - baseline, "baseline: 0.080");
  std::ofstream(Path("ds/dataset.yaml")) << manifest;
  const CommandRun other = Lkcalib("extract --dataset " + Path("ds") + " --depth-correction " +
                                   Path("cal.yaml") + " --out " + Path("c3.yaml"));
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("depth_correction.baseline_focal"), std::string::npos) << other.err;
  EXPECT_EQ(Slurp(Path("c3.yaml")), "old\n");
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
  // A misspelt key is named as such; a key left out, as missing.
  EXPECT_NE(run.err.find("dataset.yaml: streams.depth.scale: unknown key"), std::string::npos)
      << run.err;
  manifest.replace(manifest.find("scale: 0.001"), 12, "baseline: 0.075");
  const size_t baseline = manifest.find("baseline: 0.074999999999999997, ");
  ASSERT_NE(baseline, std::string::npos) << manifest;
  manifest.erase(baseline, 32);
  std::ofstream(Path("ds/dataset.yaml")) << manifest;
  const CommandRun missing =
      Lkcalib("extract --dataset " + Path("ds") + " --out " + Path("c.yaml"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("dataset.yaml: streams.depth.depth_scale: missing key"),
            std::string::npos)
      << missing.err;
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
  const std::string targets = "targets:\n  - name: a\n    simulate: x.yaml\n";
  const std::pair<std::string, std::string> cases[] = {
      {"format: lkcalib-experiment/2\n" + targets,
       "e.yaml: format: expected 'lkcalib-experiment/1', got 'lkcalib-experiment/2'"},
      {"format: lkcalib-experiment/1\n" + targets + "figure_pose: -2\n",
       "e.yaml: figure_pose: expected 0..100000, got -2"},
      {"format: lkcalib-experiment/1\n" + targets + "leave_one_pose_out: perhaps\n",
       "e.yaml: leave_one_pose_out: expected"},
      {"format: lkcalib-experiment/1\n" + targets + "figure_poses: 1\n",
       "e.yaml: figure_poses: unknown key"},
  };
  for (const auto& [text, expected] : cases) {
    std::ofstream(Path("e.yaml")) << text;
    const CommandRun bad = Lkcalib("experiment " + Path("e.yaml") + " --out " + Path("out"));
    EXPECT_EQ(bad.exit_code, 2) << text;
    EXPECT_NE(bad.err.find(expected), std::string::npos) << bad.err;
  }
}

// Each pipeline subcommand's help names the options the README documents for it.
TEST_F(PipelineCommands, HelpNamesEveryDocumentedPipelineOption) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> documented = {
      {"simulate", {"--config", "--out", "--threads"}},
      {"extract",
       {"--dataset", "--out", "--plane-threshold", "--ransac-iterations", "--laser-line-threshold",
        "--project-onto-line", "--depth-correction", "--depth-correction-method"}},
      {"experiment", {"--out"}}};
  for (const auto& [sub, options] : documented) {
    const CommandRun run = Lkcalib(sub + " --help");
    EXPECT_EQ(run.exit_code, 0) << sub;
    for (const std::string& option : options)
      EXPECT_NE(run.out.find("  " + option + " "), std::string::npos) << sub << " " << option;
  }
}

}  // namespace

namespace {

// A version 1 manifest (written before streams, tests/data/datasets/) over the files the
// current simulator writes for the same capture: the same poses, and extract gives the
// same correspondences, byte for byte, as from the version 2 manifest.
TEST_F(PipelineCommands, AVersion1DatasetExtractsAsItsVersion2Rewrite) {
  std::ofstream(Path("sim.yaml")) << "format: lkcalib-sim/1\nbase: " << LKCALIB_SOURCE_DIR
                                  << "/experiments/sim/paper_modified.yaml\nposes: 5\n"
                                  << "write_raw_disparity: true\n";
  ASSERT_EQ(Lkcalib("simulate --config " + Path("sim.yaml") + " --out " + Path("v2")).exit_code, 0);
  const lkcalib::Dataset v2 = lkcalib::ReadDataset(Path("v2"));
  fs::copy(Path("v2"), Path("v1"), fs::copy_options::recursive);
  fs::copy_file(std::string(LKCALIB_SOURCE_DIR) + "/tests/data/datasets/simulated_v1.dataset.yaml",
                Path("v1/dataset.yaml"), fs::copy_options::overwrite_existing);
  const lkcalib::Dataset v1 = lkcalib::ReadDataset(Path("v1"));
  ASSERT_EQ(v1.poses.size(), v2.poses.size());
  for (size_t j = 0; j < v1.poses.size(); ++j) {
    EXPECT_EQ(v1.poses[j].files, v2.poses[j].files);
    EXPECT_EQ(v1.poses[j].raw, v2.poses[j].raw);
    EXPECT_EQ(*v1.poses[j].roi->box, *v2.poses[j].roi->box);
    EXPECT_EQ(v1.poses[j].ground_truth->laser_beams, v2.poses[j].ground_truth->laser_beams);
  }
  for (const std::string version : {"v1", "v2"}) {
    const CommandRun run =
        Lkcalib("extract --dataset " + Path(version) + " --out " + Path(version + ".yaml"));
    ASSERT_EQ(run.exit_code, 0) << version << ": " << run.err;
  }
  const std::string v1_text = Slurp(Path("v1.yaml")), v2_text = Slurp(Path("v2.yaml"));
  EXPECT_NE(v2_text.find("poses:"), std::string::npos);
  EXPECT_EQ(v1_text.substr(v1_text.find("poses:")), v2_text.substr(v2_text.find("poses:")));
}

}  // namespace
