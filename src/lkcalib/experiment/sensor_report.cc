#include "lkcalib/experiment/sensor_report.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/common/format.h"
#include "lkcalib/experiment/config.h"
#include "lkcalib/experiment/provenance.h"
#include "lkcalib/experiment/sensor_measurement.h"
#include "lkcalib/experiment/sensor_report_config.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/yaml_fields.h"
#include "sim/simulator.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;

std::string FormatNumber(double value) {
  // Metres and degrees to a micrometre / microdegree: stable bytes, enough digits.
  return std::abs(value) >= 1.0 ? Fixed(value, 4) : Fixed(value, 6);
}

std::string FidelityCsv(const std::vector<FidelityRow>& rows) {
  std::ostringstream out;
  out << "sensor,property,condition,model,anchor,ratio,source\n";
  for (const FidelityRow& row : rows) {
    out << row.sensor << "," << row.property << "," << CsvField(row.condition) << ","
        << FormatNumber(row.model) << "," << FormatNumber(row.anchor) << "," << Fixed(row.ratio, 4)
        << "," << CsvField(row.source) << "\n";
  }
  return out.str();
}

std::string Readme(const SensorReportConfig& config, const std::vector<FidelityRow>& rows) {
  std::ostringstream out;
  out << "# Sensor models against their measured anchors\n\n"
      << "Made by `lkcalib experiment experiments/sensors.yaml --out results/sensors` and\n"
      << "`/usr/bin/python3 scripts/plot_sensors.py results/sensors` (both run by\n"
      << "`scripts/reproduce`). Every row of `sensor_fidelity.csv` names its source; a row is\n"
      << "checked when its model is (`checked` in the config) and its property has a tolerance\n"
      << "there, and `tests/experiments` fails when a checked row leaves it.\n\n";
  std::map<std::string, std::pair<int, int>> summary;  // sensor/property: held, checked
  for (const FidelityRow& row : rows) {
    if (!row.checked) continue;
    auto& entry = summary[row.sensor + " " + row.property];
    entry.second++;
    entry.first += row.Holds();
  }
  out << "| sensor and property | rows within tolerance |\n|---|---|\n";
  for (const auto& [name, count] : summary)
    out << "| " << name << " | " << count.first << " / " << count.second << " |\n";
  out << "\n## Ratios (model / anchor)\n\n"
      << "| sensor | property | condition | model | anchor | ratio | tolerance |\n"
      << "|---|---|---|---|---|---|---|\n";
  for (const FidelityRow& row : rows) {
    out << "| " << row.sensor << " | " << row.property << " | " << row.condition << " | "
        << FormatNumber(row.model) << " | " << FormatNumber(row.anchor) << " | "
        << Fixed(row.ratio, 3) << " | "
        << (row.checked ? "±" + Fixed(100 * row.tolerance, 0) + " %" + (row.Holds() ? "" : " FAILS")
                        : "reported")
        << " |\n";
  }
  out << "\n## Sources\n\n";
  std::set<std::string> sources;
  for (const FidelityRow& row : rows) sources.insert(row.source);
  for (const std::string& source : sources) out << "- " << source << "\n";
  out << "\nFigures: `depth_sigma.png` (depth sigma against distance with both measured\n"
      << "curves), `laser_sigma.png`, `crenels.png` (amplitude against incidence and range,\n"
      << "with the paper's point), `dropouts.png` (rate against incidence). Config: `"
      << fs::path(config.path).filename().string() << "`, seed " << config.seed << ".\n";
  return out.str();
}

}  // namespace

bool FidelityRow::Holds() const { return !checked || std::abs(ratio - 1.0) <= tolerance; }

bool IsSensorReportConfig(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  return root.IsMap() && root["format"] && root["format"].IsScalar() &&
         root["format"].Scalar() == "lkcalib-sensors/1";
}

SensorReport BuildSensorReport(const std::string& config_path, const std::string& command) {
  const SensorReportConfig config = ReadSensorReportConfig(config_path);
  FidelityRows rows;
  rows.config = &config;
  std::ostringstream depth_curves, laser_curve, crenel_curve, dropout_curve;
  depth_curves << "model,scene,incidence_deg,z_m,sigma_m,khoshelham_m,nguyen_m\n";
  laser_curve << "range_m,sigma_m,datasheet_half_bound_m\n";
  crenel_curve << "range_m,incidence_deg,amplitude_m\n";
  dropout_curve << "incidence_deg,segment_loss_rate,dark_loss_rate\n";
  YAML::Node resolved(YAML::NodeType::Map);
  for (const SensorReportModel& model : config.models) {
    const sim::SimulationConfig sim = sim::ParseSimulationConfig(
        MergeYaml(LoadYamlWithBase(config.simulate), model.overlay), config.simulate);
    resolved[model.name] = sim.resolved["depth_camera"];
    MeasureDepthScenes(config, model, sim.depth_camera, &rows, &depth_curves);
    MeasureCaptures(config, model, &rows, &depth_curves);
  }
  const sim::SimulationConfig base =
      sim::ParseSimulationConfig(LoadYamlWithBase(config.simulate), config.simulate);
  resolved["laser"] = base.resolved["laser"];
  MeasureLaser(config, base, &rows, &laser_curve, &crenel_curve, &dropout_curve);

  SensorReport report;
  report.rows = rows.rows;
  report.fidelity_csv = FidelityCsv(report.rows);
  report.depth_csv = depth_curves.str();
  report.laser_csv = laser_curve.str();
  report.crenel_csv = crenel_curve.str();
  report.dropout_csv = dropout_curve.str();
  report.readme = Readme(config, report.rows);
  report.run_yaml = FormatReportRunYaml(command, config_path, "resolved_sensors", resolved);
  return report;
}

SensorReport RunSensorReport(const std::string& config_path, const std::string& out_folder) {
  SensorReport report =
      BuildSensorReport(config_path, "lkcalib experiment " + config_path + " --out " + out_folder);
  std::error_code ec;
  fs::create_directories(out_folder, ec);
  if (ec) throw InputError(out_folder + ": cannot create the results folder: " + ec.message());
  const fs::path out(out_folder);
  WriteFileAtomically((out / "sensor_fidelity.csv").string(), report.fidelity_csv);
  WriteFileAtomically((out / "depth_sigma.csv").string(), report.depth_csv);
  WriteFileAtomically((out / "laser_sigma.csv").string(), report.laser_csv);
  WriteFileAtomically((out / "crenels.csv").string(), report.crenel_csv);
  WriteFileAtomically((out / "dropouts.csv").string(), report.dropout_csv);
  WriteFileAtomically((out / "README.md").string(), report.readme);
  WriteFileAtomically((out / "run.yaml").string(), report.run_yaml);
  return report;
}

}  // namespace lkcalib
