// `lkcalib calibrate`: correspondences -> every requested solver -> Table-1-style table
// on stdout and `lkcalib-calibration/1` on --output.
#include <iostream>
#include <memory>

#include "lkcalib/calib/observability.h"
#include "lkcalib/calib/pose_rejection.h"
#include "lkcalib/calib/registry.h"
#include "lkcalib/cli/commands.h"
#include "lkcalib/common/error.h"
#include "lkcalib/eval/calibration_report.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/correspondences.h"
#include "lkcalib/io/transform_yaml.h"

namespace lkcalib {
namespace {

struct CalibrateArgs {
  std::string correspondences;
  std::string methods = "all";
  bool reject_poses = false;
  double threshold = 0.0;
  bool threshold_given = false;
  std::uint64_t seed = 0;
  std::string output;
  std::string ground_truth;
  double min_normal_spread_deg = ObservabilityOptions().min_normal_spread_deg;
  bool limited_memory_hessian = false;
};

int RunCalibrate(const CalibrateArgs& args) {
  const std::vector<std::string> methods = ParseMethodList(args.methods);
  const CorrespondenceSet input = ReadCorrespondences(args.correspondences);
  if (!args.ground_truth.empty()) ReadDepthFromLaser(args.ground_truth);  // fail before solving

  ObservabilityOptions observability;
  observability.source = args.correspondences;
  observability.min_normal_spread_deg = args.min_normal_spread_deg;
  SolverOptions solver_options;
  solver_options.ipopt_exact_hessian = !args.limited_memory_hessian;

  std::vector<PoseObservation> used = input.poses;
  std::optional<PoseRejectionResult> rejection;
  if (args.reject_poses) {
    CheckObservability(input.poses, observability);
    PoseRejectionOptions rejection_options;
    if (args.threshold_given) rejection_options.threshold = args.threshold;
    rejection_options.seed = args.seed;
    rejection = RejectInconsistentPoses(input.poses, rejection_options, solver_options);
    used.clear();
    for (const PoseObservation& pose : input.poses) {
      for (int id : rejection->inlier_ids) {
        if (id == pose.id) used.push_back(pose);
      }
    }
  }
  CheckObservability(used, observability);
  const std::vector<SolverResult> results = RunMethods(used, methods, solver_options);

  CalibrationReport report = BuildCalibrationReport(input.poses, used, results);
  report.source = args.correspondences;
  report.frame_plane = input.frame_plane;
  report.rejection = rejection;
  if (!args.ground_truth.empty()) report.ground_truth = ReadDepthFromLaser(args.ground_truth);
  for (const SolverResult& result : results) {
    if (!result.depth_from_laser.rotation.allFinite() ||
        !result.depth_from_laser.translation.allFinite()) {
      throw std::runtime_error("solver " + result.method +
                               " produced a non-finite transform; "
                               "nothing written");
    }
  }
  const std::string yaml = FormatCalibrationYaml(report);
  WriteFileAtomically(args.output, yaml);
  std::cout << FormatTable(report);
  std::cout << "wrote " << args.output << "\n";
  return 0;
}

}  // namespace

CommandRunner AddCalibrateCommand(CLI::App* app) {
  auto args = std::make_shared<CalibrateArgs>();
  app->add_option("--correspondences", args->correspondences,
                  "lkcalib-correspondences/1 file (planes + laser points per pose)")
      ->required();
  app->add_option("--methods", args->methods,
                  "'all' or a comma-separated list of linear, t, rt, rt-ipopt, beam")
      ->capture_default_str();
  app->add_flag("--reject-poses", args->reject_poses,
                "Find and drop poses inconsistent with the rest (robust search over pose "
                "subsets)");
  auto* threshold = app->add_option("--threshold", args->threshold,
                                    "Per-pose RMS orthogonal error (metres) above which a pose is "
                                    "rejected; automatic when not given");
  app->add_option("--seed", args->seed, "Seed for sampled pose subsets")->capture_default_str();
  app->add_option("--min-normal-spread", args->min_normal_spread_deg,
                  "Refuse poses whose plane normals spread less than this (degrees)")
      ->capture_default_str();
  app->add_flag("--ipopt-limited-memory", args->limited_memory_hessian,
                "rt-ipopt with a limited-memory Hessian instead of the exact one");
  app->add_option("--output", args->output, "Where to write lkcalib-calibration/1 YAML")
      ->required();
  app->add_option("--ground-truth", args->ground_truth,
                  "YAML with the true depth_from_laser {R, t} (simulated data): report errors");
  return [args, threshold] {
    args->threshold_given = threshold->count() > 0;
    if (args->threshold_given && !args->reject_poses) {
      throw InputError("--threshold: only meaningful with --reject-poses");
    }
    return RunCalibrate(*args);
  };
}

}  // namespace lkcalib
