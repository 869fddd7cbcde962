// The fusion experiment (experiment/fusion_experiment.h): the shipped config meets issue
// 13's "done when" and gives the committed results/fusion/ byte for byte; a table of
// another size and place than the shipped one meets it too, with the same bytes on 1 and 2
// threads; a bad config is one line naming the file and the field.
#include "lkcalib/experiment/fusion_experiment.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "lkcalib/common/error.h"
#include "testing/files.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;
const std::string kSource = LKCALIB_SOURCE_DIR;

// Without the line that names the output folder.
std::string WithoutCommandLine(const std::string& readme) {
  std::istringstream in(readme);
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.rfind("Made by `", 0) != 0) out += line + "\n";
  }
  return out;
}

fs::path FreshFolder(const std::string& name) {
  return testing::FreshFolder("lkcalib_fusion_" + name);
}

const FusionMetricsRow& Row(const FusionExperimentResult& result, const std::string& scenario,
                            const std::string& calibration) {
  for (const FusionMetricsRow& row : result.rows) {
    if (row.scenario == scenario && row.calibration == calibration) return row;
  }
  throw std::runtime_error("no row " + scenario + ", " + calibration);
}

// Issue 13's "done when" on one scenario and calibration.
void ExpectTheTableIsFound(const DetectionMetrics& m, const std::string& what) {
  ASSERT_GT(m.beams_with_obstacle, 0) << what;
  EXPECT_LE(m.detected_laser, m.beams_with_obstacle / 2) << what << ": the laser alone";
  EXPECT_GE(m.detected_fused, 0.95 * m.beams_with_obstacle) << what << ": fused";
  EXPECT_LT(m.MedianFusedError(), 0.03) << what;
  EXPECT_LE(m.false_obstacle_beams, 0.01 * m.beams) << what;
}

void ExpectSameFiles(const fs::path& committed, const fs::path& fresh) {
  int compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(committed)) {
    if (!entry.is_regular_file()) continue;
    const fs::path relative = fs::relative(entry.path(), committed);
    if (relative == "run.yaml") continue;  // the revision and the folders of the run
    ASSERT_TRUE(fs::exists(fresh / relative)) << relative << " is not made by a fresh run";
    std::string want = testing::Slurp(entry.path()), got = testing::Slurp(fresh / relative);
    if (relative == "README.md") {
      want = WithoutCommandLine(want);
      got = WithoutCommandLine(got);
    }
    EXPECT_TRUE(want == got) << committed.string() << "/" << relative.string()
                             << " differs from a fresh run: regenerate with scripts/reproduce";
    ++compared;
  }
  EXPECT_GT(compared, 10);
  for (const auto& entry : fs::recursive_directory_iterator(fresh)) {
    if (!entry.is_regular_file()) continue;
    const fs::path relative = fs::relative(entry.path(), fresh);
    if (*relative.begin() == "datasets") continue;  // inputs, moved out by scripts/reproduce
    EXPECT_TRUE(fs::exists(committed / relative)) << relative << " is not committed";
  }
}

// experiments/NAME.yaml run into a fresh folder, every file checked against the
// committed results/NAME/; the result, for the test's own checks.
FusionExperimentResult RunShippedAndCompare(const std::string& name) {
  const fs::path out = FreshFolder(name);
  FusionExperimentResult result =
      RunFusionExperiment(kSource + "/experiments/" + name + ".yaml", out.string());
  ExpectSameFiles(kSource + "/results/" + name, out);
  fs::remove_all(out);
  return result;
}

TEST(FusionExperiment, ShippedConfigFindsTheTableAndMatchesTheCommittedResults) {
  const FusionExperimentResult result = RunShippedAndCompare("fusion");
  ExpectTheTableIsFound(Row(result, "table", "rt").metrics, "table, rt");
  ExpectTheTableIsFound(Row(result, "table", "truth").metrics, "table, truth");
  // A calibration error shows: 3 deg of pitch lifts the floor into the band.
  EXPECT_GT(Row(result, "table", "truth+pitch_3deg").metrics.false_obstacle_beams,
            10 * Row(result, "table", "truth").metrics.false_obstacle_beams);
  // The chair's seat is below the laser: only depth sees its front.
  EXPECT_EQ(Row(result, "chair", "rt").metrics.detected_laser, 0);
  EXPECT_GE(Row(result, "chair", "rt").metrics.detected_fused,
            0.95 * Row(result, "chair", "rt").metrics.beams_with_obstacle);
}

TEST(FusionExperiment, RealUnitConfigMatchesTheCommittedResults) {
  const FusionExperimentResult result = RunShippedAndCompare("fusion_real_unit");
  // rt-depth corrects the unit the other methods cannot see.
  ExpectTheTableIsFound(Row(result, "table", "rt-depth").metrics, "real unit, rt-depth");
  EXPECT_LT(Row(result, "table", "rt").metrics.detected_fused,
            0.8 * Row(result, "table", "rt").metrics.beams_with_obstacle);
}

TEST(FusionExperiment, AFloorPlaneKeepsTheTableFoundUnderAPitchedCalibration) {
  const FusionExperimentResult result = RunShippedAndCompare("fusion_floor");
  // 3 deg of pitch: the height band lets the floor in (results/fusion/), its plane does not.
  ExpectTheTableIsFound(Row(result, "table", "truth+pitch_3deg").metrics, "floor plane, pitch 3");
  ExpectTheTableIsFound(Row(result, "table", "truth+z_-5cm").metrics, "floor plane, z -5 cm");
  ExpectTheTableIsFound(Row(result, "table", "rt").metrics, "floor plane, rt");
}

// Another table (smaller, lower, further, to the right, turned the other way) fused with
// the methods' estimates of the shipped calibration capture; the scenario on one thread and
// on two gives the same metrics.
TEST(FusionExperiment, AnotherTableIsFoundTooWithTheSameBytesOnOneAndTwoThreads) {
  const fs::path out = FreshFolder("other_table");
  const fs::path config = out / "other.yaml";
  std::ofstream(config) << "format: lkcalib-fusion/1\n"
                        << "calibration: {simulate: " << kSource
                        << "/experiments/sim/paper_modified.yaml}\n"
                        << "methods: [linear, rt]\n"
                        << "extraction: {plane_threshold: 0.02, ransac_iterations: 1000,\n"
                        << "             laser_line_threshold: 0.07, project_onto_line: true}\n"
                        << "fusion: {min_height: -0.40, max_height: 0.55, range_max: 5.6}\n"
                        << "scenarios:\n";
  for (int threads : {1, 2}) {
    std::ofstream(config, std::ios::app)
        << "  - name: other_" << threads << "\n    simulate: " << kSource
        << "/experiments/fusion/table.yaml\n    overlay:\n      threads: " << threads
        << "\n      seed: 31\n      scene:\n        furniture:\n"
        << "          - {kind: table, x: 2.3, y: -0.35, yaw_deg: -25, width: 0.9, depth: 0.6,"
           " height: 0.68, leg: 0.04}\n";
  }
  const FusionExperimentResult result = RunFusionExperiment(config.string(), (out / "r").string());
  ExpectTheTableIsFound(Row(result, "other_1", "rt").metrics, "another table, rt");
  const std::string csv = testing::Slurp(out / "r" / "fusion_metrics.csv");
  std::string one, two;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("other_1,", 0) == 0) one += line.substr(8) + "\n";
    if (line.rfind("other_2,", 0) == 0) two += line.substr(8) + "\n";
  }
  EXPECT_FALSE(one.empty());
  EXPECT_EQ(one, two);
  fs::remove_all(out);
}

TEST(FusionExperiment, ABadConfigNamesTheFileAndTheField) {
  const fs::path out = FreshFolder("bad");
  const std::string header = "format: lkcalib-fusion/1\ncalibration: {simulate: " + kSource +
                             "/experiments/sim/paper_modified.yaml}\n";
  const std::string table =
      "scenarios: [{name: t, simulate: " + kSource + "/experiments/fusion/table.yaml}]\n";
  struct Case {
    std::string text, expected;
  };
  const Case cases[] = {
      {header + table + "fusoin: {}\n", "fusoin: unknown key"},
      {header + table + "maps: [rt-magic]\n", "maps: expected 'truth'"},
      {header + table + "fusion: {min_height: 0.5, max_height: 0.2}\n", "fusion.max_height"},
      {header + table + "perturbations: [{name: 'a/b'}]\n", "perturbations[0].name"},
      {header + "scenarios: [{name: t, simulate: " + kSource +
           "/experiments/sim/paper_rig.yaml}]\n",
       "scene.robot_height: expected > 0"},
      {header, "scenarios"},
      {"format: lkcalib-fusion/2\n" + header.substr(header.find('\n') + 1) + table,
       "format: expected 'lkcalib-fusion/1', got 'lkcalib-fusion/2'"},
      {header + table + "detection_tolerance: 2\n", "detection_tolerance: expected 0-1 m"},
      {header + table + "figure_pose: -1\n", "figure_pose: expected 0..100000, got -1"},
      {header + table + "fusion: {pixel_stride: 0}\n", "fusion.pixel_stride: expected 1..16"},
      {header + table + "fusion: {floor: tiles}\n", "fusion.floor: expected 'band' or 'ransac'"},
  };
  for (const Case& c : cases) {
    const fs::path config = out / "bad.yaml";
    std::ofstream(config) << c.text;
    try {
      RunFusionExperiment(config.string(), (out / "r").string());
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find(c.expected), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
    EXPECT_FALSE(fs::exists(out / "r")) << c.text;  // nothing written
  }
  fs::remove_all(out);
}

}  // namespace
}  // namespace lkcalib
