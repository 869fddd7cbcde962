// `lkcalib experiment CONFIG --out DIR`: the paper's results from one config
// (experiments/paper.yaml): each target is simulated (or read as a dataset), extracted,
// calibrated with every method, and its reprojection errors tabulated as the paper's
// Table 1, Kruskal-Wallis between methods (Table 2) and between targets (Table 3), in
// sample (as the paper) and leave-one-pose-out.
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>

#include "lkcalib/calib/observability.h"
#include "lkcalib/calib/registry.h"
#include "lkcalib/cli/commands.h"
#include "lkcalib/common/error.h"
#include "lkcalib/common/format.h"
#include "lkcalib/eval/kruskal_wallis.h"
#include "lkcalib/eval/metrics.h"
#include "lkcalib/eval/summary.h"
#include "lkcalib/extraction/extract.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/yaml_fields.h"
#ifdef LKCALIB_HAVE_EMBREE
#include "sim/simulator.h"
#endif

namespace lkcalib {
namespace {

namespace fs = std::filesystem;

struct TargetSpec {
  std::string name;
  std::string simulate;  // sim config path (resolved), or
  std::string dataset;   // dataset folder (resolved)
  YAML::Node overlay;    // merged over the sim config (Basalt-style), may be null
};

// `overlay` merged into `base`, maps recursively, anything else replaced.
YAML::Node Merge(const YAML::Node& base, const YAML::Node& overlay) {
  if (!overlay.IsDefined() || overlay.IsNull()) return YAML::Clone(base);
  if (!base.IsDefined() || !base.IsMap() || !overlay.IsMap()) return YAML::Clone(overlay);
  YAML::Node merged = YAML::Clone(base);
  for (const auto& entry : overlay) {
    const std::string key = entry.first.as<std::string>();
    merged[key] = Merge(base[key], entry.second);
  }
  return merged;
}

// The sim config a target resolves to: its file with the experiment's overlay.
YAML::Node ResolvedSimConfig(const TargetSpec& spec) {
  return Merge(LoadYamlFile(spec.simulate), spec.overlay);
}

struct ExperimentConfig {
  std::string path;
  std::vector<TargetSpec> targets;
  ExtractionOptions extraction;
  std::vector<std::string> methods;
  bool leave_one_pose_out = true;
  std::vector<std::string> table3_targets;  // the two targets compared by Table 3
  int figure_pose = 0;                      // the pose of Figures 1, 2 and 4
};

// The paper's Table 1 (cm), anchors.md: [target][stat][metric][method].
struct PaperValue {
  const char* target;
  const char* stat;
  const char* metric;
  double linear, t, rt, beam;
};
const PaperValue kPaperTable1[] = {
    {"chessboard", "mean", "orthogonal", 11.62, 2.55, 2.33, 2.42},
    {"chessboard", "mean", "beam", 13.80, 3.00, 2.71, 2.79},
    {"chessboard", "std", "orthogonal", 7.11, 1.92, 1.85, 1.79},
    {"chessboard", "std", "beam", 9.54, 2.43, 2.45, 2.29},
    {"chessboard", "min", "orthogonal", 0.03, 0.03, 0.03, 0.00},
    {"chessboard", "min", "beam", 0.03, 0.03, 0.03, 0.00},
    {"chessboard", "max", "orthogonal", 26.01, 7.92, 10.58, 8.81},
    {"chessboard", "max", "beam", 41.01, 12.49, 15.64, 13.23},
    {"modified", "mean", "orthogonal", 4.66, 1.75, 1.64, 1.71},
    {"modified", "mean", "beam", 6.37, 2.37, 2.30, 2.23},
    {"modified", "std", "orthogonal", 2.74, 1.27, 1.16, 1.27},
    {"modified", "std", "beam", 4.01, 1.69, 1.77, 1.54},
    {"modified", "min", "orthogonal", 0.51, 0.02, 0.04, 0.02},
    {"modified", "min", "beam", 0.15, 0.02, 0.04, 0.02},
    {"modified", "max", "orthogonal", 12.35, 6.60, 4.89, 6.66},
    {"modified", "max", "beam", 16.91, 8.05, 7.71, 6.80},
};

std::optional<double> PaperTable1(const std::string& target, const std::string& stat,
                                  const std::string& metric, const std::string& method) {
  for (const PaperValue& v : kPaperTable1) {
    if (target != v.target || stat != v.stat || metric != v.metric) continue;
    if (method == "linear") return v.linear;
    if (method == "t") return v.t;
    if (method == "rt" || method == "rt-ipopt") return v.rt;
    if (method == "beam") return v.beam;
  }
  return std::nullopt;
}

const char* PaperName(const std::string& method) {
  if (method == "linear") return "Linear";
  if (method == "t") return "t opt.";
  if (method == "rt") return "R & t opt.";
  if (method == "rt-ipopt") return "R & t opt. (Ipopt, H)";
  if (method == "beam") return "beam opt.";
  return "?";
}

std::string PValue(double p) {
  std::ostringstream out;
  if (p < 1e-6) {
    out << std::scientific << std::setprecision(1) << p;
  } else {
    out << std::fixed << std::setprecision(4) << p;
  }
  return out.str();
}

std::string Resolve(const std::string& config_path, const std::string& relative) {
  const fs::path p(relative);
  return p.is_absolute() ? relative
                         : (fs::path(config_path).parent_path() / p).lexically_normal().string();
}

ExperimentConfig ReadExperimentConfig(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  const YamlContext context(path, "");
  ExperimentConfig config;
  config.path = path;
  const std::string format = context.String(context.Require(root, "", "format"), "format");
  if (format != "lkcalib-experiment/1")
    context.Fail("format", "expected 'lkcalib-experiment/1', got '" + format + "'");
  const YAML::Node targets = context.Require(root, "", "targets");
  if (!targets.IsSequence() || targets.size() == 0)
    context.Fail("targets", "a list of targets", targets);
  for (size_t i = 0; i < targets.size(); ++i) {
    const std::string field = "targets[" + std::to_string(i) + "]";
    TargetSpec spec;
    spec.name = context.String(context.Require(targets[i], field, "name"), field + ".name");
    if (targets[i]["simulate"]) {
      spec.simulate = Resolve(path, context.String(targets[i]["simulate"], field + ".simulate"));
      if (targets[i]["overlay"]) {
        spec.overlay = targets[i]["overlay"];
        if (!spec.overlay.IsMap())
          context.Fail(field + ".overlay", "a map merged over the sim config", spec.overlay);
      }
    } else if (targets[i]["dataset"]) {
      spec.dataset = Resolve(path, context.String(targets[i]["dataset"], field + ".dataset"));
    } else {
      context.Fail(field, "expected a 'simulate' (sim config) or 'dataset' (folder) key");
    }
    for (const TargetSpec& other : config.targets) {
      if (other.name == spec.name) context.Fail(field + ".name", "expected unique target names");
    }
    config.targets.push_back(spec);
  }
  config.methods = AvailableMethodNames();
  if (root["methods"]) {
    const YAML::Node methods = root["methods"];
    std::string list;
    if (methods.IsScalar()) {
      list = methods.Scalar();
    } else if (methods.IsSequence()) {
      for (size_t i = 0; i < methods.size(); ++i)
        list += (i ? "," : "") + context.String(methods[i], "methods");
    } else {
      context.Fail("methods", "'all' or a list of methods", methods);
    }
    config.methods = ParseMethodList(list);
  }
  if (root["extraction"]) {
    const YAML::Node e = root["extraction"];
    if (e["plane_threshold"])
      config.extraction.plane.distance_threshold =
          context.FiniteDouble(e["plane_threshold"], "extraction.plane_threshold");
    if (e["ransac_iterations"])
      config.extraction.plane.max_iterations =
          context.Integer(e["ransac_iterations"], "extraction.ransac_iterations");
    if (e["laser_line_threshold"])
      config.extraction.line.ransac_threshold =
          context.FiniteDouble(e["laser_line_threshold"], "extraction.laser_line_threshold");
    if (e["project_onto_line"])
      config.extraction.line.project_onto_line =
          context.Bool(e["project_onto_line"], "extraction.project_onto_line");
    if (e["use_ground_truth_beams"])
      config.extraction.use_ground_truth_beams =
          context.Bool(e["use_ground_truth_beams"], "extraction.use_ground_truth_beams");
    std::string error;
    if (!config.extraction.plane.Check(&error) || !config.extraction.line.Check(&error))
      context.Fail("extraction", error);
  }
  if (root["leave_one_pose_out"])
    config.leave_one_pose_out = context.Bool(root["leave_one_pose_out"], "leave_one_pose_out");
  if (root["figure_pose"]) config.figure_pose = context.Integer(root["figure_pose"], "figure_pose");
  if (root["table3"]) {
    const YAML::Node t3 = root["table3"];
    if (!t3.IsSequence() || t3.size() != 2)
      context.Fail("table3", "a list of the two target names to compare", t3);
    for (size_t i = 0; i < 2; ++i) {
      const std::string name = context.String(t3[i], "table3");
      bool known = false;
      for (const TargetSpec& spec : config.targets) known = known || spec.name == name;
      if (!known) context.Fail("table3", "expected names listed in targets, got '" + name + "'");
      config.table3_targets.push_back(name);
    }
  }
  return config;
}

// Absolute errors of one method in one metric, in pose order, and their pose ids.
struct ErrorSample {
  std::vector<int> pose;
  std::vector<int> point;
  std::vector<double> orthogonal;
  std::vector<double> beam;
};

void Append(const std::vector<PointError>& errors, ErrorSample* sample) {
  for (const PointError& e : errors) {
    sample->pose.push_back(e.pose_id);
    sample->point.push_back(e.point_index);
    sample->orthogonal.push_back(std::abs(e.orthogonal));
    sample->beam.push_back(std::abs(e.beam));
  }
}

struct TargetRun {
  std::string name;
  std::vector<PoseObservation> observations;
  std::vector<SolverResult> results;             // in-sample, per method
  std::map<std::string, ErrorSample> in_sample;  // per method
  std::map<std::string, ErrorSample> lopo;       // per method
  std::optional<RigidTransform> ground_truth;
  Dataset dataset;
  ExtractionResult extraction;
};

std::string RunGit(const std::string& folder) {
  const std::string command = "git -C '" + folder + "' rev-parse HEAD 2>/dev/null";
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return "unknown";
  char buffer[128] = {0};
  std::string out;
  while (std::fgets(buffer, sizeof(buffer), pipe)) out += buffer;
  ::pclose(pipe);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out.empty() ? "unknown" : out;
}

void WriteText(const fs::path& path, const std::string& text) {
  WriteFileAtomically(path.string(), text);
}

// Figures 1, 2 and 4: the ROI cloud with its RANSAC inliers, the raw laser points and
// the fitted line, for one pose of each target (plotted by scripts/plot_figures.py).
void WriteFigureData(const TargetRun& run, int pose_id, const ExtractionOptions& options,
                     const fs::path& folder) {
  for (size_t j = 0; j < run.dataset.poses.size(); ++j) {
    const DatasetPose& pose = run.dataset.poses[j];
    if (pose.id != pose_id || !run.extraction.poses[j].ok) continue;
    const DepthImage depth = ReadDepthPng(run.dataset.Path(pose.depth), run.dataset.depth_camera);
    const std::vector<Eigen::Vector3d> cloud =
        BackProject(depth, run.dataset.depth_camera, pose.roi);
    std::vector<int> inliers;
    FitTargetPlane(cloud, options.plane, &inliers);
    std::vector<char> is_inlier(cloud.size(), 0);
    for (int i : inliers) is_inlier[i] = 1;
    std::ostringstream out;
    out << "x,y,z,inlier\n" << std::setprecision(6);
    for (size_t i = 0; i < cloud.size(); i += 4) {  // every 4th point is plenty for a plot
      out << cloud[i].x() << "," << cloud[i].y() << "," << cloud[i].z() << "," << int(is_inlier[i])
          << "\n";
    }
    WriteText(folder / (run.name + "_cloud.csv"), out.str());
    const LineFit& line = run.extraction.poses[j].line;
    std::ostringstream laser;
    laser << "x,y,projected_x,projected_y\n" << std::setprecision(9);
    for (size_t i = 0; i < line.raw_points.size(); ++i) {
      laser << line.raw_points[i].x() << "," << line.raw_points[i].y() << "," << line.points[i].x()
            << "," << line.points[i].y() << "\n";
    }
    WriteText(folder / (run.name + "_laser.csv"), laser.str());
  }
}

TargetRun RunTarget(const TargetSpec& spec, const ExperimentConfig& config, const fs::path& out) {
  TargetRun run;
  run.name = spec.name;
  std::string folder = spec.dataset;
  if (!spec.simulate.empty()) {
#ifdef LKCALIB_HAVE_EMBREE
    folder = (out / "datasets" / spec.name).string();
    fs::remove_all(folder);
    sim::Simulate(sim::ParseSimulationConfig(ResolvedSimConfig(spec), spec.simulate), folder);
#else
    throw InputError(config.path + ": target " + spec.name +
                     ": simulate: this build has no simulator (Embree not found)");
#endif
  }
  run.dataset = ReadDataset(folder);
  run.ground_truth = run.dataset.depth_from_laser;
  run.extraction = ExtractCorrespondences(run.dataset, config.extraction);
  run.observations = run.extraction.correspondences.poses;
  WriteCorrespondences((out / (spec.name + ".correspondences.yaml")).string(),
                       run.extraction.correspondences);
  ObservabilityOptions observability;
  observability.source = folder;
  CheckObservability(run.observations, observability);
  const SolverOptions options;
  run.results = RunMethods(run.observations, config.methods, options);
  for (const SolverResult& result : run.results) {
    Append(ComputePointErrors(run.observations, result.depth_from_laser),
           &run.in_sample[result.method]);
  }
  if (config.leave_one_pose_out) {
    SolverOptions lopo_options;
    lopo_options.compute_covariance = false;
    for (size_t j = 0; j < run.observations.size(); ++j) {
      std::vector<PoseObservation> rest;
      for (size_t k = 0; k < run.observations.size(); ++k) {
        if (k != j) rest.push_back(run.observations[k]);
      }
      const std::vector<SolverResult> results = RunMethods(rest, config.methods, lopo_options);
      for (const SolverResult& result : results) {
        Append(ComputePointErrors({run.observations[j]}, result.depth_from_laser),
               &run.lopo[result.method]);
      }
    }
  }
  return run;
}

const std::vector<double>& Values(const ErrorSample& sample, const std::string& metric) {
  return metric == "orthogonal" ? sample.orthogonal : sample.beam;
}

struct Outputs {
  std::string errors_csv, table1_csv, table1_md, table1_tex, table2_csv, table3_csv;
};

Outputs BuildTables(const std::vector<TargetRun>& runs, const ExperimentConfig& config, bool lopo) {
  Outputs o;
  const char* metrics[] = {"orthogonal", "beam"};
  const char* stats[] = {"mean", "std", "min", "max"};
  std::ostringstream errors, t1, md, tex, t2, t3;
  errors << "target,method,metric,pose,point,error_m\n";
  t1 << "target,stat,metric,method,value_cm\n";
  t2 << "target,metric,method_a,method_b,H,p\n";
  t3 << "method,metric,H,p\n";
  for (const TargetRun& run : runs) {
    const auto& samples = lopo ? run.lopo : run.in_sample;
    for (const std::string& method : config.methods) {
      const ErrorSample& s = samples.at(method);
      for (const char* metric : metrics) {
        const std::vector<double>& values = Values(s, metric);
        for (size_t i = 0; i < values.size(); ++i) {
          errors << run.name << "," << method << "," << metric << "," << s.pose[i] << ","
                 << s.point[i] << "," << RoundTrip(values[i]) << "\n";
        }
      }
    }
    md << "### " << run.name << (lopo ? " (leave-one-pose-out)" : " (in sample, as the paper)")
       << "\n\n";
    md << "| Stat | Reproj. |";
    for (const std::string& m : config.methods) md << " " << PaperName(m) << " |";
    md << "\n|---|---|";
    for (size_t i = 0; i < config.methods.size(); ++i) md << "---:|";
    md << "\n";
    tex << "% " << run.name << "\n\\begin{tabular}{ll" << std::string(config.methods.size(), 'r')
        << "}\n\\hline\nStat & Reproj.";
    for (const std::string& m : config.methods) tex << " & " << PaperName(m);
    tex << " \\\\\n\\hline\n";
    for (const char* stat : stats) {
      for (const char* metric : metrics) {
        md << "| " << (std::string(metric) == "orthogonal" ? stat : "") << " | " << metric << " |";
        tex << (std::string(metric) == "orthogonal" ? stat : "") << " & " << metric;
        for (const std::string& method : config.methods) {
          const SummaryStatistics summary = SummarizeAbsolute(Values(samples.at(method), metric));
          const double value = std::string(stat) == "mean"  ? summary.mean
                               : std::string(stat) == "std" ? summary.std_dev
                               : std::string(stat) == "min" ? summary.min
                                                            : summary.max;
          t1 << run.name << "," << stat << "," << metric << "," << method << ","
             << Fixed(100 * value, 4) << "\n";
          md << " " << Fixed(100 * value, 2) << " |";
          tex << " & " << Fixed(100 * value, 2);
        }
        md << "\n";
        tex << " \\\\\n";
      }
    }
    md << "\n";
    tex << "\\hline\n\\end{tabular}\n\n";
    for (const char* metric : metrics) {
      for (size_t a = 0; a < config.methods.size(); ++a) {
        for (size_t b = a + 1; b < config.methods.size(); ++b) {
          const KruskalWallisResult kw =
              KruskalWallis({Values(samples.at(config.methods[a]), metric),
                             Values(samples.at(config.methods[b]), metric)});
          t2 << run.name << "," << metric << "," << config.methods[a] << "," << config.methods[b]
             << "," << RoundTrip(kw.h) << "," << RoundTrip(kw.p) << "\n";
        }
      }
    }
  }
  if (config.table3_targets.size() == 2) {
    const TargetRun* first = nullptr;
    const TargetRun* second = nullptr;
    for (const TargetRun& run : runs) {
      if (run.name == config.table3_targets[0]) first = &run;
      if (run.name == config.table3_targets[1]) second = &run;
    }
    for (const std::string& method : config.methods) {
      for (const char* metric : metrics) {
        const auto& a = lopo ? first->lopo : first->in_sample;
        const auto& b = lopo ? second->lopo : second->in_sample;
        const KruskalWallisResult kw =
            KruskalWallis({Values(a.at(method), metric), Values(b.at(method), metric)});
        t3 << method << "," << metric << "," << RoundTrip(kw.h) << "," << RoundTrip(kw.p) << "\n";
      }
    }
  }
  o.errors_csv = errors.str();
  o.table1_csv = t1.str();
  o.table1_md = md.str();
  o.table1_tex = tex.str();
  o.table2_csv = t2.str();
  o.table3_csv = t3.str();
  return o;
}

double MeanError(const TargetRun& run, const std::string& method, const std::string& metric,
                 bool lopo) {
  return SummarizeAbsolute(Values((lopo ? run.lopo : run.in_sample).at(method), metric)).mean;
}

double PairP(const TargetRun& run, const std::string& a, const std::string& b,
             const std::string& metric) {
  return KruskalWallis({Values(run.in_sample.at(a), metric), Values(run.in_sample.at(b), metric)})
      .p;
}

std::string BuildReadme(const std::vector<TargetRun>& runs, const ExperimentConfig& config,
                        const std::string& command) {
  std::ostringstream out;
  out << "# Reproduction of Devaux, Hadj-Abdelkader & Colle (RFIA 2014), Tables 1-3 and Figure "
         "6\n\n";
  out << "Everything in this folder was written by\n\n```\n" << command << "\n```\n\n";
  out << "(`scripts/reproduce` runs it, then `scripts/plot_figures.py` for the PNG figures). The "
         "data are "
         "simulated captures (`experiments/sim/`), so the ground truth is known: the paper's were "
         "real. "
         "The statistics below are **in sample**, as the paper's: every pose is used to calibrate "
         "and to "
         "measure. `*_lopo.*` files hold the same tables **leave-one-pose-out** (calibrate without "
         "a pose, "
         "measure on it), the honest estimate of the error on new data.\n\n";
  out << "## Table 1: reprojection error (cm), ours beside the paper's\n\n";
  out << "Each cell: ours / paper (ratio ours ÷ paper). `rt-ipopt` is compared with the paper's R "
         "& t opt.\n\n";
  for (const TargetRun& run : runs) {
    out << "### " << run.name << "\n\n| Stat | Reproj. |";
    for (const std::string& m : config.methods) out << " " << PaperName(m) << " |";
    out << "\n|---|---|";
    for (size_t i = 0; i < config.methods.size(); ++i) out << "---|";
    out << "\n";
    for (const char* stat : {"mean", "std", "min", "max"}) {
      for (const char* metric : {"orthogonal", "beam"}) {
        out << "| " << (std::string(metric) == "orthogonal" ? stat : "") << " | " << metric << " |";
        for (const std::string& method : config.methods) {
          const SummaryStatistics s = SummarizeAbsolute(Values(run.in_sample.at(method), metric));
          const double ours = 100 * (std::string(stat) == "mean"  ? s.mean
                                     : std::string(stat) == "std" ? s.std_dev
                                     : std::string(stat) == "min" ? s.min
                                                                  : s.max);
          out << " " << Fixed(ours, 2);
          const std::optional<double> paper = PaperTable1(run.name, stat, metric, method);
          if (paper) {
            out << " / " << Fixed(*paper, 2);
            if (*paper > 0) out << " (" << Fixed(ours / *paper, 2) << ")";
          }
          out << " |";
        }
        out << "\n";
      }
    }
    out << "\n";
    if (run.ground_truth) {
      out << "Error of each calibration against the simulator's ground truth (" << run.name
          << "): ";
      for (size_t i = 0; i < run.results.size(); ++i) {
        const RigidTransform& r = run.results[i].depth_from_laser;
        out << (i ? "; " : "") << run.results[i].method << " "
            << Fixed(RotationAngleBetween(r.rotation, run.ground_truth->rotation) * 180 /
                         3.14159265358979323846,
                     2)
            << "° / " << Fixed(1000 * (r.translation - run.ground_truth->translation).norm(), 1)
            << " mm";
      }
      out << ".\n\n";
    }
  }
  // What the reprojection error cannot show: the error of the calibration itself.
  bool any_truth = false;
  for (const TargetRun& run : runs) any_truth = any_truth || run.ground_truth.has_value();
  if (any_truth) {
    out << "## What the ground truth adds\n\n";
    for (const TargetRun& run : runs) {
      if (!run.ground_truth) continue;
      for (const SolverResult& result : run.results) {
        if (result.method != "rt") continue;
        const double degrees =
            RotationAngleBetween(result.depth_from_laser.rotation, run.ground_truth->rotation) *
            180 / 3.14159265358979323846;
        const double millimetres =
            1000 * (result.depth_from_laser.translation - run.ground_truth->translation).norm();
        out << "- " << run.name << ": `rt` reprojects with a mean orthogonal error of "
            << Fixed(100 * MeanError(run, "rt", "orthogonal", false), 2) << " cm, yet it is "
            << Fixed(degrees, 2) << "° and " << Fixed(millimetres, 1)
            << " mm from the true depth_from_laser.\n";
      }
    }
    out << "\nA small in-sample reprojection error does not mean an accurate extrinsic: a depth "
           "error "
           "the rigid model cannot represent (a scale, a disparity offset) is absorbed by the "
           "weakly "
           "observed directions (the laser's tilt and height), and the residual stays small.\n\n";
  }
  // Findings, in words, from the numbers above.
  out << "## The paper's findings, checked\n\n";
  std::vector<std::string> nonlinear;
  for (const std::string& m : config.methods) {
    if (m != "linear") nonlinear.push_back(m);
  }
  const bool has_linear =
      std::find(config.methods.begin(), config.methods.end(), "linear") != config.methods.end();
  for (const TargetRun& run : runs) {
    if (has_linear) {
      double worst_p = 0.0;
      bool linear_worse = true;
      for (const std::string& m : nonlinear) {
        for (const char* metric : {"orthogonal", "beam"}) {
          worst_p = std::max(worst_p, PairP(run, "linear", m, metric));
          linear_worse = linear_worse &&
                         MeanError(run, "linear", metric, false) > MeanError(run, m, metric, false);
        }
      }
      out << "- " << run.name
          << ": linear worse than every nonlinear method, Kruskal-Wallis p < 1e-6 in both "
          << "metrics: **" << (linear_worse && worst_p < 1e-6 ? "holds" : "does not hold")
          << "** (largest p " << PValue(worst_p) << ").\n";
    }
    // Every pair of nonlinear methods, in both metrics; name the pairs that differ.
    double smallest_p = 1.0;
    std::string significant;
    for (size_t a = 0; a < nonlinear.size(); ++a) {
      for (size_t b = a + 1; b < nonlinear.size(); ++b) {
        double pair_p = 1.0;
        for (const char* metric : {"orthogonal", "beam"}) {
          pair_p = std::min(pair_p, PairP(run, nonlinear[a], nonlinear[b], metric));
        }
        smallest_p = std::min(smallest_p, pair_p);
        if (pair_p <= 0.05) {
          significant += (significant.empty() ? "" : ", ") + nonlinear[a] + " vs " + nonlinear[b] +
                         " p " + PValue(pair_p);
        }
      }
    }
    out << "- " << run.name
        << ": no significant difference among the nonlinear methods (p > 0.05): **"
        << (smallest_p > 0.05 ? "holds" : "does not hold") << "** ("
        << (significant.empty() ? "smallest p " + PValue(smallest_p) : "differing: " + significant)
        << ").\n";
    bool within = true;
    std::string worst;
    for (const std::string& m : nonlinear) {
      const std::optional<double> paper = PaperTable1(run.name, "mean", "orthogonal", m);
      if (!paper) continue;
      for (const char* metric : {"orthogonal", "beam"}) {
        const double ratio =
            100 * MeanError(run, m, metric, false) / *PaperTable1(run.name, "mean", metric, m);
        if (ratio < 0.5 || ratio > 2.0) {
          within = false;
          worst += " " + m + "/" + metric + " " + Fixed(ratio, 2);
        }
      }
    }
    if (PaperTable1(run.name, "mean", "orthogonal", "t")) {
      out << "- " << run.name << ": nonlinear means within a factor 2 of the paper's: **"
          << (within ? "holds" : "does not hold") << "**"
          << (within ? "" : " (" + worst.substr(1) + ")") << ".\n";
    }
  }
  if (config.table3_targets.size() == 2) {
    const TargetRun* a = nullptr;
    const TargetRun* b = nullptr;
    for (const TargetRun& run : runs) {
      if (run.name == config.table3_targets[0]) a = &run;
      if (run.name == config.table3_targets[1]) b = &run;
    }
    bool better = true;
    std::string detail;
    for (const std::string& m : config.methods) {
      const double ea = MeanError(*a, m, "orthogonal", false),
                   eb = MeanError(*b, m, "orthogonal", false);
      const double p = KruskalWallis({Values(a->in_sample.at(m), "orthogonal"),
                                      Values(b->in_sample.at(m), "orthogonal")})
                           .p;
      better = better && eb < ea;
      detail += (detail.empty() ? "" : "; ") + m + " " + Fixed(100 * ea, 2) + " vs " +
                Fixed(100 * eb, 2) + " cm, p " + PValue(p);
    }
    out << "- " << b->name << " better than " << a->name
        << " for every method in the orthogonal metric (Table 3): **"
        << (better ? "holds" : "does not hold") << "** (" << detail << ").\n";
  }
  out << "\n## Leave-one-pose-out mean errors (cm, orthogonal / beam)\n\n| target |";
  for (const std::string& m : config.methods) out << " " << m << " |";
  out << "\n|---|";
  for (size_t i = 0; i < config.methods.size(); ++i) out << "---|";
  out << "\n";
  for (const TargetRun& run : runs) {
    if (run.lopo.empty()) continue;
    out << "| " << run.name << " |";
    for (const std::string& m : config.methods) {
      out << " " << Fixed(100 * MeanError(run, m, "orthogonal", true), 2) << " / "
          << Fixed(100 * MeanError(run, m, "beam", true), 2) << " |";
    }
    out << "\n";
  }
  out << "\nIn-sample errors are what the paper reports. Leave-one-pose-out over in-sample mean "
         "(orthogonal):";
  for (const TargetRun& run : runs) {
    if (run.lopo.empty()) continue;
    out << " " << run.name << ":";
    for (const std::string& m : config.methods) {
      out << " " << m << " "
          << Fixed(MeanError(run, m, "orthogonal", true) / MeanError(run, m, "orthogonal", false),
                   2);
    }
    out << ";";
  }
  out << " a ratio above 1 is error the in-sample figure hides.\n";
  // rt and rt-ipopt minimise the same cost: where a fold's minima differ, say so.
  if (std::count(config.methods.begin(), config.methods.end(), "rt") &&
      std::count(config.methods.begin(), config.methods.end(), "rt-ipopt")) {
    for (const TargetRun& run : runs) {
      if (run.lopo.empty()) continue;
      const double a = MeanError(run, "rt", "orthogonal", true),
                   b = MeanError(run, "rt-ipopt", "orthogonal", true);
      if (std::abs(a - b) > 1e-4) {
        out << "\n"
            << run.name << ": leave-one-pose-out, `rt` and `rt-ipopt` differ (" << Fixed(100 * a, 2)
            << " vs " << Fixed(100 * b, 2)
            << " cm): in some folds the two solvers, which minimise the same cost, end in "
            << "different local minima, the sign of a flat, ill-conditioned cost (see the ground "
               "truth above).\n";
      }
    }
  }
  out << "\n";
  out << "## Files\n\n- `errors.csv`: `target,method,metric,pose,point,error_m`, one row per laser "
         "point, "
         "method and metric (absolute error, the sample of every statistic); `errors_lopo.csv` "
         "likewise.\n"
         "- `table1.csv` / `.md` / `.tex`: Table 1; `table2.csv`: Kruskal-Wallis between methods; "
         "`table3.csv`: between targets (`*_lopo.*` for leave-one-pose-out).\n"
         "- `figure6.png` (box plots), `figure1_2.png` (RANSAC plane over the ROI cloud), "
         "`figure4.png` "
         "(raw laser points over the fitted line): `scripts/plot_figures.py`.\n"
         "- `run.yaml`: the resolved config, seeds and git revision (the only file that changes "
         "run to run).\n";
  return out.str();
}

int RunExperiment(const std::string& config_path, const std::string& out_folder) {
  const ExperimentConfig config = ReadExperimentConfig(config_path);
  const fs::path out(out_folder);
  std::error_code ec;
  fs::create_directories(out / "figure_data", ec);
  if (ec) throw InputError(out_folder + ": cannot create: " + ec.message());
  std::vector<TargetRun> runs;
  for (const TargetSpec& spec : config.targets) {
    std::cerr << "experiment: " << spec.name << "\n";
    runs.push_back(RunTarget(spec, config, out));
    WriteFigureData(runs.back(), config.figure_pose, config.extraction, out / "figure_data");
  }
  const Outputs in_sample = BuildTables(runs, config, false);
  WriteText(out / "errors.csv", in_sample.errors_csv);
  WriteText(out / "table1.csv", in_sample.table1_csv);
  WriteText(out / "table1.md", in_sample.table1_md);
  WriteText(out / "table1.tex", in_sample.table1_tex);
  WriteText(out / "table2.csv", in_sample.table2_csv);
  WriteText(out / "table3.csv", in_sample.table3_csv);
  if (config.leave_one_pose_out) {
    const Outputs lopo = BuildTables(runs, config, true);
    WriteText(out / "errors_lopo.csv", lopo.errors_csv);
    WriteText(out / "table1_lopo.csv", lopo.table1_csv);
    WriteText(out / "table1_lopo.md", lopo.table1_md);
    WriteText(out / "table2_lopo.csv", lopo.table2_csv);
    WriteText(out / "table3_lopo.csv", lopo.table3_csv);
  }
  const std::string command = "lkcalib experiment " + config_path + " --out " + out_folder;
  WriteText(out / "README.md", BuildReadme(runs, config, command));

  // Run metadata: everything else in the folder is a function of the config alone.
  std::ostringstream run;
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof(date), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  run << "command: \"" << command << "\"\ndate: " << date << "\ngit_revision: "
      << RunGit(fs::path(config_path).parent_path().string().empty()
                    ? "."
                    : fs::path(config_path).parent_path().string())
      << "\nmethods: [";
  for (size_t i = 0; i < config.methods.size(); ++i) run << (i ? ", " : "") << config.methods[i];
  run << "]\nextraction: {plane_threshold: " << config.extraction.plane.distance_threshold
      << ", ransac_iterations: " << config.extraction.plane.max_iterations
      << ", laser_line_threshold: " << config.extraction.line.ransac_threshold
      << ", project_onto_line: " << (config.extraction.line.project_onto_line ? "true" : "false")
      << "}\n";
  run << "leave_one_pose_out: " << (config.leave_one_pose_out ? "true" : "false") << "\ntargets:\n";
  for (const TargetSpec& spec : config.targets) {
    run << "  - name: " << spec.name << "\n";
    if (!spec.simulate.empty()) {
      run << "    simulate: " << spec.simulate << "\n    resolved_config: |\n";
      YAML::Emitter emitter;
      emitter << ResolvedSimConfig(spec);
      std::istringstream in(emitter.c_str());
      std::string line;
      while (std::getline(in, line)) run << "      " << line << "\n";
    } else {
      run << "    dataset: " << spec.dataset << "\n";
    }
  }
  WriteText(out / "run.yaml", run.str());
  std::cout << in_sample.table1_md << "wrote " << out_folder << "\n";
  return 0;
}

}  // namespace

CommandRunner AddExperimentCommand(CLI::App* app) {
  struct Args {
    std::string config;
    std::string out;
  };
  auto args = std::make_shared<Args>();
  app->add_option("config", args->config,
                  "Experiment config (lkcalib-experiment/1), e.g. experiments/paper.yaml")
      ->required();
  app->add_option("--out", args->out, "Folder for the results")->required();
  return [args] { return RunExperiment(args->config, args->out); };
}

}  // namespace lkcalib
