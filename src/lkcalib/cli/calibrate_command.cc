// `lkcalib calibrate`: correspondences -> every requested solver -> Table-1-style table
// on stdout and, with --output, `lkcalib-calibration/1` (eval/calibration_report.h).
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
#include "lkcalib/io/geometry_yaml.h"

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
  std::string loss = "none";
  double min_normal_spread_deg = ObservabilityOptions().min_normal_spread_deg;
  bool limited_memory_hessian = false;
};

// "all" is every method the input allows: rt-depth only with the depth camera's
// intrinsics (calib/registry.h), and dropped with a note (not a failure) when the poses
// cannot determine the unit; asked for by name, either is an error.
void DropDepthUnitMethod(std::vector<std::string>* methods, const std::string& why) {
  for (const std::string& method : KeepMethodsWithoutDepthCamera(true, methods).dropped)
    std::cerr << "note: " << method << " skipped (--methods all): " << why << "\n";
}

int RunCalibrate(const CalibrateArgs& args) {
  std::vector<std::string> methods = ParseMethodList(args.methods, "--methods");
  const bool all_methods = args.methods == "all";
  SolverOptions solver_options;
  std::string error;
  const std::optional<RobustLoss> loss = RobustLoss::Parse(args.loss, &error);
  if (!loss) throw InputError("--loss: " + error);
  solver_options.loss = *loss;
  solver_options.rt_ipopt.exact_hessian = !args.limited_memory_hessian;
  const CorrespondenceSet input = ReadCorrespondences(args.correspondences);
  solver_options.depth_unit.baseline_focal = NominalBaselineFocal(input);
  if (all_methods && !(solver_options.depth_unit.baseline_focal > 0)) {
    DropDepthUnitMethod(&methods, args.correspondences +
                                      " has no depth_camera block with a baseline (extract "
                                      "writes one)");
  }
  std::optional<RigidTransform> ground_truth;
  if (!args.ground_truth.empty()) ground_truth = ReadDepthFromLaser(args.ground_truth);

  ObservabilityOptions observability;
  observability.source = args.correspondences;
  observability.min_normal_spread_deg = args.min_normal_spread_deg;
  std::vector<PoseObservation> used = input.poses;
  std::optional<PoseRejectionResult> rejection;
  if (args.reject_poses) {
    CheckObservability(input.poses, observability);
    RobustEstimationOptions rejection_options;
    if (args.threshold_given) rejection_options.threshold = args.threshold;
    rejection_options.seed = args.seed;
    rejection = RejectInconsistentPoses(input.poses, rejection_options, solver_options);
    used = SelectPoses(input.poses, rejection->inlier_ids);
  }
  const ObservabilityReport spread = CheckObservability(used, observability);
  MethodsOutcome outcome = RunMethods(used, methods, solver_options);
  if (!outcome.ok() && all_methods) {
    const SolverSpec* failed = FindSolver(outcome.failed_method);
    if (failed != nullptr && failed->needs_depth_camera) {
      DropDepthUnitMethod(&methods, outcome.failure);
      outcome = RunMethods(used, methods, solver_options);
    }
  }
  if (!outcome.ok()) throw InputError(args.correspondences + ": " + outcome.failure);

  CalibrationReport report = BuildCalibrationReport(input.poses, used, outcome.results);
  report.source = args.correspondences;
  report.rejection = rejection;
  report.observability = spread;
  report.ground_truth = ground_truth;
  for (const SolverResult& result : outcome.results) {
    if (!result.depth_from_laser.rotation.allFinite() ||
        !result.depth_from_laser.translation.allFinite()) {
      throw std::runtime_error("solver " + result.method +
                               " produced a non-finite transform; nothing written");
    }
  }
  if (!args.output.empty()) WriteFileAtomically(args.output, FormatCalibrationYaml(report));
  std::cout << FormatTable(report);
  if (!args.output.empty()) std::cout << "wrote " << args.output << "\n";
  return 0;
}

}  // namespace

CommandRunner AddCalibrateCommand(CLI::App* app) {
  auto args = std::make_shared<CalibrateArgs>();
  app->add_option("--correspondences", args->correspondences,
                  "lkcalib-correspondences/1 file (planes + laser points per pose)")
      ->required();
  app->add_option(
         "--methods", args->methods,
         "'all' or a comma-separated list of " +
             [] {
               std::string names;
               for (const SolverSpec& s : SolverTable())
                 names += (names.empty() ? "" : ", ") + std::string(s.name);
               return names;
             }())
      ->capture_default_str();
  app->add_flag("--reject-poses", args->reject_poses,
                "Find and drop poses inconsistent with the rest (robust search over pose "
                "subsets)");
  auto* threshold = app->add_option("--threshold", args->threshold,
                                    "Per-pose RMS orthogonal error (metres) above which a pose is "
                                    "rejected; automatic when not given");
  app->add_option("--seed", args->seed, "Seed for sampled pose subsets")->capture_default_str();
  app->add_option("--loss", args->loss,
                  "Robust loss on each laser point for t, rt and beam: none, huber:SCALE or "
                  "cauchy:SCALE (metres)")
      ->capture_default_str();
  app->add_option("--min-normal-spread", args->min_normal_spread_deg,
                  "Refuse poses whose plane normals spread less than this (degrees)")
      ->capture_default_str();
  app->add_flag("--ipopt-limited-memory", args->limited_memory_hessian,
                "rt-ipopt with a limited-memory Hessian instead of the exact one");
  app->add_option("--output", args->output,
                  "Where to write lkcalib-calibration/1 YAML; without it nothing is written");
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
