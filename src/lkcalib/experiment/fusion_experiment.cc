#include "lkcalib/experiment/fusion_experiment.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

#include "lkcalib/calib/solvers/rotation_translation_depth.h"
#include "lkcalib/common/error.h"
#include "lkcalib/common/format.h"
#include "lkcalib/eval/calibration_report.h"
#include "lkcalib/experiment/config.h"
#include "lkcalib/experiment/provenance.h"
#include "lkcalib/experiment/runner.h"
#include "lkcalib/extraction/floor_plane.h"
#include "lkcalib/fusion/fused_pose.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/yaml_fields.h"
#include "lkcalib/io/yaml_section.h"
#include "lkcalib/pipeline/fuse_dataset.h"
#include "sim/simulator.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;

struct FusionConfig {
  std::string path;
  TargetSpec calibration;
  std::vector<TargetSpec> scenarios;
  std::vector<std::string> methods;
  ExtractionOptions extraction;
  FusionOptions fusion;
  // The floor dropped by its RANSAC plane in every frame too (extraction/floor_plane.h),
  // found with each calibration; otherwise by the height band alone.
  bool ransac_floor = false;
  double tolerance = 0.10;        // m: a beam is detected within this of the truth
  std::vector<std::string> maps;  // calibrations whose pictures are written
  int figure_pose = 0;            // the pose drawn
  // The truth moved by a known error (laser frame): the cost of calibration error, one
  // error at a time. Fused as calibration "truth+NAME".
  struct Perturbation {
    std::string name;
    Eigen::Vector3d rotation_deg = Eigen::Vector3d::Zero();  // rotation vector, degrees
    Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();
  };
  std::vector<Perturbation> perturbations;
};

const YamlFieldTable<FusionConfig> kFusionConfigFields = {
    {"detection_tolerance", &FusionConfig::tolerance,
     "a beam is detected within this of the truth (m), in (0, 1)"},
    {"figure_pose", &FusionConfig::figure_pose, "the pose drawn", 0, 100000},
};
const YamlFieldTable<FusionOptions> kFusionFields = {
    {"min_height", &FusionOptions::min_height, "lowest depth point kept, laser frame z (m)"},
    {"max_height", &FusionOptions::max_height, "highest, above min_height (the robot's height)"},
    {"range_min", &FusionOptions::range_min, "nearest kept in the scan plane (m), >= 0"},
    {"range_max", &FusionOptions::range_max, "farthest, above range_min (m)"},
    {"pixel_stride", &FusionOptions::pixel_stride, "every n-th pixel in u and v", 1, 16},
    {"floor_clearance", &FusionOptions::floor_clearance,
     "points less than this above the RANSAC floor are dropped (m), [0, 2)"},
};

Eigen::Vector3d ParseVector3(const YAML::Node& node, const YamlContext& context,
                             const std::string& field) {
  if (!node.IsSequence() || node.size() != 3) context.Fail(field, "a list of 3 numbers", node);
  return {context.FiniteDouble(node[0], field), context.FiniteDouble(node[1], field),
          context.FiniteDouble(node[2], field)};
}

TargetSpec ParseSpec(const YAML::Node& node, const YamlContext& context, const std::string& path,
                     const std::string& field, bool named) {
  RequireKnownKeys(node, context, field,
                   named ? std::set<std::string>{"name", "simulate", "overlay"}
                         : std::set<std::string>{"simulate", "overlay"});
  TargetSpec spec;
  spec.name =
      named ? context.String(context.Require(node, field, "name"), field + ".name") : "calibration";
  spec.simulate = ResolveConfigPath(
      path, context.String(context.Require(node, field, "simulate"), field + ".simulate"));
  if (node["overlay"])
    spec.overlay = ReadOverlay(node["overlay"], context, path, field + ".overlay");
  return spec;
}

FusionConfig ReadFusionConfig(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  const YamlContext context(path, "");
  if (!root.IsMap()) context.Fail("document", "a map with format, calibration and scenarios", root);
  YAML::Node resolved(YAML::NodeType::Map);  // not kept: the run writes its own run.yaml
  const YamlSection top(
      root, context, "",
      KeysOf(kFusionConfigFields, {"format", "description", "calibration", "methods", "extraction",
                                   "fusion", "maps", "perturbations", "scenarios"}),
      resolved);
  FusionConfig config;
  config.path = path;
  top.RequireFormat("lkcalib-fusion/1");
  std::string description;
  top.Get("description", &description);
  top.Read(kFusionConfigFields, &config);
  if (!(config.tolerance > 0 && config.tolerance < 1))
    context.Fail("detection_tolerance", "expected 0-1 m");
  config.calibration =
      ParseSpec(context.Require(root, "", "calibration"), context, path, "calibration", false);
  const YAML::Node scenarios = context.Require(root, "", "scenarios");
  if (!scenarios.IsSequence() || scenarios.size() == 0)
    context.Fail("scenarios", "a list of scenarios (name, simulate)", scenarios);
  for (size_t i = 0; i < scenarios.size(); ++i) {
    const std::string field = "scenarios[" + std::to_string(i) + "]";
    TargetSpec spec = ParseSpec(scenarios[i], context, path, field, true);
    for (const TargetSpec& other : config.scenarios) {
      if (other.name == spec.name) context.Fail(field + ".name", "expected unique scenario names");
    }
    config.scenarios.push_back(spec);
  }
  config.methods = ParseMethods(root["methods"], context, path);
  config.extraction = ParseExtractionOptions(root["extraction"], context, "extraction");
  const YamlSection fusion(top.Child("fusion"), context, "fusion", KeysOf(kFusionFields, {"floor"}),
                           resolved["fusion"]);
  FusionOptions& o = config.fusion;
  fusion.Read(kFusionFields, &o);
  if (!(o.max_height > o.min_height))
    context.Fail("fusion.max_height", "expected above fusion.min_height");
  if (!(o.range_min >= 0 && o.range_max > o.range_min))
    context.Fail("fusion.range_max", "expected 0 <= range_min < range_max");
  if (!(o.floor_clearance >= 0 && o.floor_clearance < 2))
    context.Fail("fusion.floor_clearance", "expected 0-2 m");
  std::string floor = "band";
  fusion.Get("floor", &floor);
  if (floor != "band" && floor != "ransac")
    context.Fail("fusion.floor", "expected 'band' or 'ransac', got '" + floor + "'");
  config.ransac_floor = floor == "ransac";
  if (root["maps"]) {
    const YAML::Node maps = root["maps"];
    if (!maps.IsSequence()) context.Fail("maps", "a list of calibrations (truth or methods)", maps);
    for (size_t i = 0; i < maps.size(); ++i) {
      config.maps.push_back(context.String(maps[i], "maps"));  // checked below
    }
  }
  if (root["perturbations"]) {
    const YAML::Node list = root["perturbations"];
    if (!list.IsSequence())
      context.Fail("perturbations", "a list of {name, rotation_deg, translation_m}", list);
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string field = "perturbations[" + std::to_string(i) + "]";
      RequireKnownKeys(list[i], context, field, {"name", "rotation_deg", "translation_m"});
      FusionConfig::Perturbation p;
      p.name = context.String(context.Require(list[i], field, "name"), field + ".name");
      if (p.name.empty() || p.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz"
                                                     "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") !=
                                std::string::npos) {
        context.Fail(field + ".name", "expected letters, digits, '_', '-' or '.' (a folder name)");
      }
      if (list[i]["rotation_deg"])
        p.rotation_deg = ParseVector3(list[i]["rotation_deg"], context, field + ".rotation_deg");
      if (list[i]["translation_m"])
        p.translation_m = ParseVector3(list[i]["translation_m"], context, field + ".translation_m");
      config.perturbations.push_back(p);
    }
  }
  for (const std::string& name : config.maps) {
    bool known = name == "truth" || std::find(config.methods.begin(), config.methods.end(), name) !=
                                        config.methods.end();
    for (const auto& p : config.perturbations) known = known || name == "truth+" + p.name;
    if (!known)
      context.Fail("maps",
                   "expected 'truth', 'truth+PERTURBATION' or a method, got '" + name + "'");
  }
  return config;
}

// One calibration to fuse with: the truth or a method's estimate.
struct Calibration {
  std::string name;
  RigidTransform depth_from_laser;
  std::optional<DepthUnitCorrection> unit;
};

std::string Percent(int part, int whole) {
  return whole > 0 ? Fixed(100.0 * part / whole, 1) + " %" : "-";
}

std::string MetricsCsv(const std::vector<FusionMetricsRow>& rows) {
  std::ostringstream csv;
  csv << "scenario,calibration,beams_with_obstacle,detected_laser,detected_fused,"
         "median_range_error_fused_m,false_obstacle_beams\n";
  for (const FusionMetricsRow& row : rows) {
    const DetectionMetrics& m = row.metrics;
    const double median = m.MedianFusedError();
    csv << row.scenario << "," << row.calibration << "," << m.beams_with_obstacle << ","
        << m.detected_laser << "," << m.detected_fused << ","
        << (std::isnan(median)   ? ""
            : std::isinf(median) ? "inf"
                                 : Fixed(median, 4))
        << "," << m.false_obstacle_beams << "\n";
  }
  return csv.str();
}

std::string Readme(const FusionConfig& config, const std::vector<FusionMetricsRow>& rows,
                   const TargetRun& calibration_run, double laser_height,
                   const std::string& command) {
  std::ostringstream out;
  out << "# Fusion: the depth camera fills the laser's blind spots\n\n"
      << "Made by `" << command << "`\n(`scripts/reproduce` runs it); every number below is "
      << "computed from `fusion_metrics.csv`,\nwhich that command writes.\n\n"
      << "The paper's Section 4: the depth points between " << Fixed(config.fusion.min_height, 2)
      << " and " << Fixed(config.fusion.max_height, 2) << " m\n"
      << "(laser frame, z up; the laser " << Fixed(laser_height, 2) << " m above the floor: from "
      << Fixed(100 * (config.fusion.min_height + laser_height), 0) << " cm to "
      << Fixed(config.fusion.max_height + laser_height, 2)
      << " m above it) are taken from the depth frame into the\n"
      << "laser frame with a calibration, binned on the laser's beams, and the fused range is\n"
      << "d = min(l, l_K). "
      << (config.ransac_floor
              ? "The floor is dropped by its own plane too: PCL's RANSAC finds it among the depth\n"
                "points below the scan plane in every frame, with each calibration, and points "
                "less\n"
                "than " +
                    Fixed(100 * config.fusion.floor_clearance, 0) +
                    " cm above it are dropped (`extraction/floor_plane.h`). "
              : "")
      << "Each scenario (`experiments/fusion/`) is simulated with the true\n"
      << "obstacle range of every beam (the nearest obstacle between the floor and\n"
      << "`scene.robot_height`, ray cast in the 3-D scene). A beam is detected when a range is\n"
      << "within " << Fixed(100 * config.tolerance, 0)
      << " cm of the truth. `beams_with_obstacle` counts the beams whose nearest obstacle\n"
      << "is the scenario's furniture (not the room's walls nor the target at the back). A false\n"
      << "obstacle is a beam, of all " << (rows.empty() ? 0 : rows.front().metrics.beams)
      << " over the poses, whose fused range is nearer than the truth by\n"
      << "more than the tolerance, or a return where there is nothing. The median error counts a\n"
      << "beam without a fused return as infinite.\n\n"
      << "Calibrations: the truth; the truth moved by one known error (`truth+NAME`, laser frame,\n"
      << "`perturbations` in the config); and every method calibrated on `"
      << fs::path(config.calibration.simulate).filename().string() << "`\n("
      << calibration_run.observations.size() << " poses of the same rig"
      << (calibration_run.unit_error.empty()
              ? ""
              : ", the Kinect with its own error: " + calibration_run.unit_error)
      << "; `calibration.yaml`). Their distance to the truth:\n\n"
      << "| method | rotation error (deg) | translation error (mm) |\n|---|---:|---:|\n";
  for (const SolverResult& result : calibration_run.results) {
    if (!calibration_run.ground_truth) break;
    const RigidTransform& truth = *calibration_run.ground_truth;
    const Eigen::Matrix3d delta = result.depth_from_laser.rotation * truth.rotation.transpose();
    const double angle =
        std::acos(std::clamp((delta.trace() - 1.0) / 2.0, -1.0, 1.0)) * 180.0 / M_PI;
    out << "| " << result.method << " | " << Fixed(angle, 2) << " | "
        << Fixed(1000 * (result.depth_from_laser.translation - truth.translation).norm(), 1)
        << " |\n";
  }
  out << "\n| scenario | calibration | beams on obstacle | laser detects | fused detects | "
         "median error, fused (cm) | false obstacle beams |\n|---|---|---:|---:|---:|---:|---:|\n";
  for (const FusionMetricsRow& row : rows) {
    const DetectionMetrics& m = row.metrics;
    const double median = m.MedianFusedError();
    out << "| " << row.scenario << " | " << row.calibration << " | " << m.beams_with_obstacle
        << " | " << Percent(m.detected_laser, m.beams_with_obstacle) << " | "
        << Percent(m.detected_fused, m.beams_with_obstacle) << " | "
        << (std::isnan(median)   ? "-"
            : std::isinf(median) ? "none"
                                 : Fixed(100 * median, 1))
        << " | " << m.false_obstacle_beams << " (" << Percent(m.false_obstacle_beams, m.beams)
        << ") |\n";
  }
  out << "\nPictures, pose " << config.figure_pose
      << " of each scenario, for the calibrations in `maps`: `SCENARIO/CALIBRATION/fused/"
      << PoseStem(config.figure_pose) << ".png` (top-down: laser, depth, fused, the true "
      << "obstacles, a 4 m circle, the robot as an arrow) and `overlay/"
      << PoseStem(config.figure_pose)
      << ".png` (the laser in the depth image, coloured by its distance to the depth surface);\n"
      << "`fused/" << PoseStem(config.figure_pose)
      << ".csv` is what `lkcalib fuse` writes for them. To fuse a scenario by hand:\n"
      << "`lkcalib simulate --config experiments/fusion/table.yaml --out table` then\n"
      << "`lkcalib fuse --dataset table --calibration results/fusion/calibration.yaml "
         "--method rt --min-height "
      << Fixed(config.fusion.min_height, 2) << " --max-height "
      << Fixed(config.fusion.max_height, 2) << " --range-min " << RoundTrip(config.fusion.range_min)
      << " --range-max " << RoundTrip(config.fusion.range_max)
      << (config.ransac_floor
              ? " --floor ransac --floor-clearance " + RoundTrip(config.fusion.floor_clearance)
              : "")
      << " --out fused`\n(its `fused/000.csv` is this folder's `table/rt/fused/000.csv`).\n";
  return out.str();
}

}  // namespace

bool IsFusionExperimentConfig(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  return root.IsMap() && root["format"] && root["format"].IsScalar() &&
         root["format"].Scalar() == "lkcalib-fusion/1";
}

FusionExperimentResult RunFusionExperiment(const std::string& config_path,
                                           const std::string& out_folder) {
  const FusionConfig config = ReadFusionConfig(config_path);
  const std::string command = "lkcalib experiment " + config_path + " --out " + out_folder;
  // Every scenario is read before anything is run: a bad one fails first.
  std::vector<sim::SimulationConfig> scenarios;
  for (const TargetSpec& spec : config.scenarios) {
    scenarios.push_back(sim::ParseSimulationConfig(ResolvedSimConfig(spec), spec.simulate));
    if (!(scenarios.back().scene.robot_height > 0))
      throw InputError(spec.simulate +
                       ": scene.robot_height: expected > 0 (m) in a fusion scenario");
    if (scenarios.back().rig.laser_height != scenarios.front().rig.laser_height)
      throw InputError(spec.simulate + ": rig.laser_height: expected the first scenario's (" +
                       Fixed(scenarios.front().rig.laser_height, 3) +
                       " m): the fusion band is one for all");
    if (config.figure_pose >= scenarios.back().poses)
      throw InputError(config_path + ": figure_pose: expected < the poses of " + spec.simulate);
  }
  std::error_code ec;
  fs::create_directories(out_folder, ec);
  if (ec) throw InputError(out_folder + ": cannot create: " + ec.message());
  const fs::path out(out_folder);

  std::cerr << "experiment: calibration capture\n";
  ExperimentConfig calibration_config;
  calibration_config.path = config_path;
  calibration_config.targets = {config.calibration};
  calibration_config.methods = config.methods;
  calibration_config.extraction = config.extraction;
  calibration_config.leave_one_pose_out = false;
  const TargetRun run = RunTarget(config.calibration, calibration_config, out_folder);
  CalibrationReport report =
      BuildCalibrationReport(run.observations, run.observations, run.results);
  // The file's name only: the same bytes wherever the repository is.
  report.source = "simulated capture " + fs::path(config.calibration.simulate).filename().string();
  report.ground_truth = run.ground_truth;
  WriteFileAtomically((out / "calibration.yaml").string(), FormatCalibrationYaml(report));

  std::vector<Calibration> calibrations;
  if (!run.ground_truth) throw InputError(config.calibration.simulate + ": no ground truth");
  calibrations.push_back({"truth", *run.ground_truth, std::nullopt});
  for (const FusionConfig::Perturbation& p : config.perturbations) {
    // p_depth = R (R_e p_laser + t_e) + t: the error (R_e, t_e) in the laser frame.
    const Eigen::Vector3d w = p.rotation_deg * M_PI / 180.0;
    const Eigen::Matrix3d error =
        w.norm() > 0 ? Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix()
                     : Eigen::Matrix3d::Identity();
    RigidTransform moved;
    moved.rotation = run.ground_truth->rotation * error;
    moved.translation =
        run.ground_truth->rotation * p.translation_m + run.ground_truth->translation;
    calibrations.push_back({"truth+" + p.name, moved, std::nullopt});
  }
  for (const SolverResult& result : run.results) {
    Calibration c{result.method, result.depth_from_laser, std::nullopt};
    if (result.extras && result.extras->determined) c.unit = DepthUnitOf(result);
    calibrations.push_back(c);
  }

  FusionExperimentResult result;
  YAML::Node resolved(YAML::NodeType::Map);
  resolved["calibration"] = run.resolved_sim_config;
  for (size_t s = 0; s < scenarios.size(); ++s) {
    const sim::SimulationConfig& scenario = scenarios[s];
    const std::string& name = config.scenarios[s].name;
    std::cerr << "experiment: scenario " << name << "\n";
    resolved["scenarios"][name] = scenario.resolved;
    const RigidTransform& truth = scenario.rig.depth_from_laser;
    if (!truth.rotation.isApprox(run.ground_truth->rotation, 1e-12) ||
        !truth.translation.isApprox(run.ground_truth->translation, 1e-12)) {
      throw InputError(config.scenarios[s].simulate +
                       ": rig.depth_from_laser: expected the calibration capture's rig");
    }
    const DepthIntrinsics intrinsics = sim::DatasetIntrinsics(scenario.depth_camera);
    const LaserGeometry geometry{scenario.laser.angle_min, scenario.laser.angle_increment,
                                 scenario.laser.beams, scenario.laser.range_min,
                                 scenario.laser.range_max};
    std::vector<DetectionMetrics> metrics(calibrations.size());
    const std::vector<RigidTransform> targets = sim::SampleCaptureTargets(scenario);
    sim::DepthOutputs outputs;
    outputs.raw_disparity = false;
    outputs.target_mask = false;
    sim::SimulatedPose pose;
    for (int j = 0; j < scenario.poses; ++j) {
      sim::SimulatePose(scenario, j, targets[j], outputs, &pose);
      const DepthImage depth{pose.frame.width, pose.frame.height, pose.frame.depth_mm};
      std::vector<bool> counted(pose.obstacle_furniture.size());
      for (size_t i = 0; i < counted.size(); ++i) counted[i] = pose.obstacle_furniture[i] >= 0;
      for (size_t c = 0; c < calibrations.size(); ++c) {
        const Calibration& calibration = calibrations[c];
        std::optional<FloorFit> floor;
        const FusionOptions options =
            FrameFusionOptions(config.fusion, config.ransac_floor, depth, intrinsics,
                               calibration.depth_from_laser, calibration.unit, &floor);
        const bool drawn = j == config.figure_pose &&
                           std::find(config.maps.begin(), config.maps.end(), calibration.name) !=
                               config.maps.end();
        if (!drawn) {
          const FusedScan fused = FuseScan(depth, intrinsics, calibration.depth_from_laser,
                                           geometry, pose.scan, options, calibration.unit);
          metrics[c].Add(
              MeasureDetection(pose.obstacle_ranges, counted, pose.scan, fused, config.tolerance));
          continue;
        }
        // The drawn pose: FusePose fuses it once, for the files and the metrics.
        const std::string stem = PoseStem(j);
        const FusedPoseOutputs files =
            FusePose(depth, intrinsics, calibration.depth_from_laser, geometry, pose.scan, options,
                     calibration.unit, &pose.obstacle_ranges,
                     name + ", pose " + stem + ", calibration " + calibration.name);
        metrics[c].Add(MeasureDetection(pose.obstacle_ranges, counted, pose.scan, files.fused,
                                        config.tolerance));
        WriteFusedPoseFiles(out / name / calibration.name, stem, files);
      }
    }
    for (size_t c = 0; c < calibrations.size(); ++c)
      result.rows.push_back({name, calibrations[c].name, metrics[c]});
  }
  result.metrics_csv = MetricsCsv(result.rows);
  WriteFileAtomically((out / "fusion_metrics.csv").string(), result.metrics_csv);
  WriteFileAtomically(
      (out / "README.md").string(),
      Readme(config, result.rows, run, scenarios.front().rig.laser_height, command));
  WriteFileAtomically((out / "run.yaml").string(),
                      FormatReportRunYaml(command, config_path, "resolved_sim_configs", resolved));
  return result;
}

}  // namespace lkcalib
