#include "lkcalib/experiment/sensor_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include "lkcalib/common/error.h"
#include "testing/files.h"

namespace lkcalib {
namespace {

const std::string kSource = LKCALIB_SOURCE_DIR;

const SensorReport& ShippedReport() {
  static const SensorReport report =
      BuildSensorReport(kSource + "/experiments/sensors.yaml", "test");
  return report;
}

// One test on the shipped report: it takes 3 s to build (a minute under the sanitizers),
// and ctest runs every test in a process of its own.
TEST(SensorReport, HoldsItsTolerancesReproducesTheIssueAndMatchesTheCommittedResults) {
  const SensorReport& report = ShippedReport();
  // Every checked property holds its tolerance.
  std::map<std::string, int> checked;
  for (const FidelityRow& row : report.rows) {
    EXPECT_TRUE(std::isfinite(row.model) && std::isfinite(row.anchor) && std::isfinite(row.ratio))
        << row.condition;
    EXPECT_FALSE(row.source.empty()) << row.condition;
    if (!row.checked) continue;
    ++checked[row.property];
    EXPECT_TRUE(row.Holds()) << row.sensor << " " << row.property << ", " << row.condition
                             << ": ratio " << row.ratio << " outside +-" << row.tolerance;
  }
  // Every property of the issue is measured and checked.
  EXPECT_GE(checked["depth_sigma"], 27);          // 1-4 m, faced and tilted to 45 deg
  EXPECT_EQ(checked["depth_sigma_capture"], 32);  // every pose of both captures
  // The laser against the real URG-04LX: every interval of 0.5-3 m, each naming the file.
  EXPECT_EQ(checked["laser_range_sigma"], 4);
  for (const FidelityRow& row : ShippedReport().rows) {
    if (row.property == "laser_range_sigma")
      EXPECT_NE(row.source.find("laser_scan_matcher_demo.bag"), std::string::npos) << row.source;
  }
  EXPECT_EQ(checked["crenel_amplitude"], 1);
  EXPECT_EQ(checked["dropout_onset_deg"], 1);

  // simkinect is about 2.8 times the measured noise: the issue's measurement of the old
  // default, reproduced by the report's own statistic.
  int rows = 0;
  for (const FidelityRow& row : report.rows) {
    if (row.sensor != "kinect_simkinect" || row.property != "depth_sigma_capture") continue;
    ++rows;
    EXPECT_GT(row.ratio, 2.6) << row.condition;
    EXPECT_LT(row.ratio, 3.0) << row.condition;
    EXPECT_FALSE(row.checked);
  }
  EXPECT_EQ(rows, 32);

  // results/sensors/ is what a fresh run writes.
  const std::string folder = kSource + "/results/sensors/";
  EXPECT_EQ(report.fidelity_csv, testing::Slurp(folder + "sensor_fidelity.csv"))
      << "results/sensors/ differs from a fresh run: regenerate with scripts/reproduce";
  EXPECT_EQ(report.depth_csv, testing::Slurp(folder + "depth_sigma.csv"));
  EXPECT_EQ(report.laser_csv, testing::Slurp(folder + "laser_sigma.csv"));
  EXPECT_EQ(report.crenel_csv, testing::Slurp(folder + "crenels.csv"));
  EXPECT_EQ(report.dropout_csv, testing::Slurp(folder + "dropouts.csv"));
  EXPECT_EQ(report.readme, testing::Slurp(folder + "README.md"));
}

// A copy of the shipped config, with each (from, to) edit applied to its text, in a
// temporary folder beside copies of the sim configs it names.
std::string EditedConfig(const std::string& name,
                         const std::vector<std::pair<std::string, std::string>>& edits) {
  namespace fs = std::filesystem;
  const fs::path folder = testing::FreshFolder("lkcalib_sensor_report_" + name);
  fs::copy(kSource + "/experiments/sim", folder / "sim", fs::copy_options::recursive);
  std::string text = testing::Slurp(kSource + "/experiments/sensors.yaml");
  // The laser's anchor is a result of the repository's, not of the copy.
  const size_t anchor = text.find("file: ../results/");
  EXPECT_NE(anchor, std::string::npos);
  if (anchor != std::string::npos) text.replace(anchor, 17, "file: " + kSource + "/results/");
  for (const auto& [from, to] : edits) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  std::ofstream(folder / "sensors.yaml") << text;
  return (folder / "sensors.yaml").string();
}

TEST(SensorReport, AModelOutsideItsAnchorFailsTheCheck) {
  // simkinect's noise checked as if it were the default: the report must say it fails.
  // Fewer scans and no second capture keep it short; the depth rows are what fail.
  const std::string path = EditedConfig(
      "fails",
      {{"    checked: false", "    checked: true"},
       {"  scans: 200", "  scans: 20"},
       {"[sim/paper_chessboard.yaml, sim/paper_modified.yaml]", "[sim/paper_modified.yaml]"}});
  const SensorReport report = BuildSensorReport(path, "test");
  int failing = 0;
  for (const FidelityRow& row : report.rows) {
    if (row.sensor == "kinect_simkinect" && row.checked && !row.Holds()) ++failing;
  }
  EXPECT_GE(failing, 40);
}

TEST(SensorReport, ABadConfigNamesTheFileAndTheField) {
  const std::string path = EditedConfig("bad", {{"  scans: 200", "  scans: many"}});
  try {
    BuildSensorReport(path, "test");
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("sensors.yaml"), std::string::npos) << message;
    EXPECT_NE(message.find("laser.scans"), std::string::npos) << message;
  }
  // Each key of the field tables, checked where it is read.
  const std::pair<std::pair<std::string, std::string>, std::string> cases[] = {
      {{"  window_px: 60", "  window_px: 300"}, "depth.window_px: expected 4..200, got 300"},
      {{"  distances: [0.85,", "  distances: [0.1,"},
       "depth.distances: values in [0.3, 10], got 0.10000000000000001"},
      {{"seed: 1\n", "seed: -1\n"}, "seed: expected 0..2147483647, got -1"},
      {{"  erosion_px: 4", "  erosion_pix: 4"}, "captures.erosion_pix: unknown key"},
      {{"  dropout_onset_fraction: 0.05", "  dropout_onset_fraction: 1.5"},
       "laser.dropout_onset_fraction: expected a fraction in (0, 1)"},
      {{"  dropout_anchor_deg: 30", "  dropout_anchor: 30"}, "laser.dropout_anchor: unknown key"},
      {{"amplitude: 0.0576}", "amplitude: 0}"}, "laser.crenel_anchor: expected range > 0.3 m"},
  };
  for (const auto& [edit, expected] : cases) {
    const std::string bad = EditedConfig("bad_field", {edit});
    try {
      BuildSensorReport(bad, "test");
      ADD_FAILURE() << "accepted: " << edit.second;
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
    }
  }
}

}  // namespace
}  // namespace lkcalib
