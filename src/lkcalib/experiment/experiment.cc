#include "lkcalib/experiment/experiment.h"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/common/format.h"
#include "lkcalib/experiment/config.h"
#include "lkcalib/experiment/provenance.h"
#include "lkcalib/experiment/report.h"
#include "lkcalib/experiment/runner.h"
#ifdef LKCALIB_HAVE_EMBREE
#include "lkcalib/experiment/fusion_experiment.h"
#include "lkcalib/experiment/sensor_report.h"
#endif
#include "lkcalib/io/atomic_file.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;

void WriteText(const fs::path& path, const std::string& text) {
  WriteFileAtomically(path.string(), text);
}

// Figures 1, 2 and 4: the ROI cloud with its RANSAC inliers, the raw laser points and
// the fitted line, for one pose of each target (plotted by scripts/plot_figures.py).
void WriteFigureData(const TargetRun& run, int pose_id, const fs::path& folder) {
  for (const PoseExtraction& pose : run.extraction.poses) {
    if (pose.id != pose_id || !pose.ok) continue;
    std::vector<char> is_inlier(pose.cloud.size(), 0);
    for (int i : pose.plane_inliers) is_inlier[i] = 1;
    std::ostringstream out;
    out << "x,y,z,inlier\n" << std::setprecision(6);
    for (size_t i = 0; i < pose.cloud.size(); i += 4) {  // every 4th point is plenty for a plot
      out << pose.cloud[i].x() << "," << pose.cloud[i].y() << "," << pose.cloud[i].z() << ","
          << int(is_inlier[i]) << "\n";
    }
    WriteText(folder / (run.name + "_cloud.csv"), out.str());
    const LineFit& line = pose.line;
    std::ostringstream laser;
    laser << "x,y,projected_x,projected_y\n" << std::setprecision(9);
    for (size_t i = 0; i < line.raw_points.size(); ++i) {
      laser << line.raw_points[i].x() << "," << line.raw_points[i].y() << "," << line.points[i].x()
            << "," << line.points[i].y() << "\n";
    }
    WriteText(folder / (run.name + "_laser.csv"), laser.str());
  }
}

void WriteTables(const ExperimentTables& tables, const fs::path& out, const std::string& suffix,
                 bool with_tex) {
  WriteText(out / ("errors" + suffix + ".csv"), tables.errors_csv);
  WriteText(out / ("table1" + suffix + ".csv"), tables.table1_csv);
  WriteText(out / ("table1" + suffix + ".md"), tables.table1_md);
  if (with_tex) WriteText(out / ("table1" + suffix + ".tex"), tables.table1_tex);
  WriteText(out / ("table2" + suffix + ".csv"), tables.table2_csv);
  WriteText(out / ("table3" + suffix + ".csv"), tables.table3_csv);
}

}  // namespace

ExperimentSummary RunExperiment(const std::string& config_path, const std::string& out_folder) {
#ifdef LKCALIB_HAVE_EMBREE
  if (IsSensorReportConfig(config_path)) {
    const SensorReport report = RunSensorReport(config_path, out_folder);
    int checked = 0, held = 0;
    std::string failures;
    for (const FidelityRow& row : report.rows) {
      if (!row.checked) continue;
      ++checked;
      if (row.Holds()) {
        ++held;
      } else {
        failures += "outside tolerance: " + row.sensor + " " + row.property + ", " + row.condition +
                    ": ratio " + Fixed(row.ratio, 3) + "\n";
      }
    }
    return {failures + std::to_string(held) + " of " + std::to_string(checked) +
            " checked sensor properties within tolerance (sensor_fidelity.csv)\n"};
  }
  if (IsFusionExperimentConfig(config_path)) {
    const FusionExperimentResult fusion = RunFusionExperiment(config_path, out_folder);
    return {"wrote " + std::to_string(fusion.rows.size()) + " rows to " + out_folder +
            "/fusion_metrics.csv\n"};
  }
#endif
  const ExperimentConfig config = ReadExperimentConfig(config_path);
  const PaperReference reference =
      config.reference.empty() ? PaperReference() : ReadPaperReference(config.reference);
  const fs::path out(out_folder);
  std::error_code ec;
  fs::create_directories(out / "figure_data", ec);
  if (ec) throw InputError(out_folder + ": cannot create: " + ec.message());
  std::vector<TargetRun> runs;
  std::vector<YAML::Node> resolved;
  for (const TargetSpec& spec : config.targets) {
    std::cerr << "experiment: " << spec.name << "\n";
    runs.push_back(RunTarget(spec, config, out.string()));
    WriteCorrespondences((out / (spec.name + ".correspondences.yaml")).string(),
                         runs.back().extraction.correspondences);
    WriteFigureData(runs.back(), config.figure_pose, out / "figure_data");
    resolved.push_back(runs.back().resolved_sim_config);
  }
  const ExperimentTables in_sample = BuildTables(runs, config, /*lopo=*/false);
  WriteTables(in_sample, out, "", /*with_tex=*/true);
  if (config.leave_one_pose_out) {
    WriteTables(BuildTables(runs, config, /*lopo=*/true), out, "_lopo", /*with_tex=*/false);
  }
  const std::string truth_errors = BuildGroundTruthErrors(runs);
  if (!truth_errors.empty()) WriteText(out / "ground_truth_errors.csv", truth_errors);
  const std::string command = "lkcalib experiment " + config_path + " --out " + out_folder;
  WriteText(out / "README.md", BuildReadme(runs, config, reference, command));
  WriteText(out / "run.yaml", FormatRunYaml(config, command, resolved));
  return {in_sample.table1_md};
}

}  // namespace lkcalib
