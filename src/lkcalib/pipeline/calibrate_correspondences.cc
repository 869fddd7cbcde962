#include "lkcalib/pipeline/calibrate_correspondences.h"

#include <stdexcept>
#include <vector>

#include "lkcalib/calib/pose_rejection.h"
#include "lkcalib/calib/registry.h"
#include "lkcalib/calib/solvers/rotation_translation_depth.h"
#include "lkcalib/common/error.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/correspondences.h"
#include "lkcalib/io/depth_unit_file.h"
#include "lkcalib/io/geometry_yaml.h"
#include "lkcalib/io/prior_file.h"

namespace lkcalib {
namespace {

// "all" is every method the input allows: rt-depth only with the depth camera's
// intrinsics (calib/registry.h), and dropped with a note (not a failure) when the poses
// cannot determine the unit; asked for by name, either is an error.
void NoteDropped(const DepthCameraFilter& filter, const std::string& why, std::ostream& notes) {
  for (const std::string& method : filter.dropped)
    notes << "note: " << method << " skipped (--methods all): " << why << "\n";
}

void DropDepthUnitMethod(std::vector<std::string>* methods, const std::string& why,
                         std::ostream& notes) {
  NoteDropped(KeepMethodsWithoutDepthCamera(true, methods), why, notes);
}

}  // namespace

CalibrationReport CalibrateCorrespondences(const CalibrateRequest& args, std::ostream& out,
                                           std::ostream& notes) {
  std::vector<std::string> methods = ParseMethodList(args.methods, "--methods");
  const bool all_methods = args.methods == "all";
  SolverOptions solver_options;
  std::string error;
  const std::optional<RobustLoss> loss = RobustLoss::Parse(args.loss, &error);
  if (!loss) throw InputError("--loss: " + error);
  solver_options.loss = *loss;
  solver_options.rt_ipopt.exact_hessian = !args.limited_memory_hessian;
  if (!DepthUnitPrior(args.unit_prior, &solver_options.depth_unit))
    throw InputError("--unit-prior: expected none, kinect or unknown, got '" + args.unit_prior +
                     "'");
  const CorrespondenceSet input = ReadCorrespondences(args.correspondences);
  solver_options.depth_unit.baseline_focal = NominalBaselineFocal(input);
  if (input.CameraFrame() != "depth") {
    const std::string why =
        "its planes are in a colour camera's frame (frame_plane: camera "
        "without camera_from_depth), and it models a depth camera's own error";
    const DepthCameraFilter filter = KeepMethodsWithoutDepthCamera(all_methods, &methods);
    if (!filter.refused.empty())
      throw InputError("--methods: " + filter.refused + " cannot calibrate " +
                       args.correspondences + ": " + why);
    NoteDropped(filter, why, notes);
  } else if (all_methods && !(solver_options.depth_unit.baseline_focal > 0)) {
    DropDepthUnitMethod(
        &methods,
        args.correspondences + " has no depth_camera block with a baseline (extract writes one)",
        notes);
  }
  std::optional<RigidTransform> ground_truth;
  if (!args.ground_truth.empty())
    ground_truth = ReadNamedTransform(args.ground_truth, input.TransformName());

  ObservabilityOptions observability;
  observability.source = args.correspondences;
  observability.min_normal_spread_deg = args.min_normal_spread_deg;
  std::vector<PoseObservation> used = input.poses;
  std::optional<PoseRejectionResult> rejection;
  if (args.reject_poses) {
    CheckObservability(input.poses, observability);
    RobustEstimationOptions rejection_options;
    if (args.threshold) rejection_options.threshold = *args.threshold;
    rejection_options.seed = args.seed;
    rejection = RejectInconsistentPoses(input.poses, rejection_options, solver_options);
    used = SelectPoses(input.poses, rejection->inlier_ids);
  }
  std::optional<PriorSolution> prior;
  std::string observability_note;
  std::optional<ObservabilityReport> spread;
  MethodsOutcome outcome;
  if (!args.prior.empty()) {
    // The prior gives what the poses cannot: their refusal becomes a note.
    const PriorFile file = ReadPriorFile(args.prior);
    if (!file.parent_frame.empty() && file.parent_frame != input.CameraFrame())
      throw InputError(args.prior + ": parent_frame: expected " + input.CameraFrame() + " (the " +
                       args.correspondences + " planes' frame), got " + file.parent_frame);
    if (!all_methods && methods != std::vector<std::string>{"rt"})
      throw InputError("--methods: with --prior only rt runs (the MAP estimate); got " +
                       args.methods);
    try {
      spread = CheckObservability(used, observability);
    } catch (const InputError& e) {
      observability_note = e.what();
    }
    prior = SolveWithPrior(used, file.prior, solver_options);
    outcome.results.push_back(prior->result);
  } else {
    spread = CheckObservability(used, observability);
    outcome = RunMethods(used, methods, solver_options);
  }
  if (!outcome.ok() && all_methods) {
    const SolverSpec* failed = FindSolver(outcome.failed_method);
    if (failed != nullptr && failed->needs_depth_camera) {
      DropDepthUnitMethod(&methods, outcome.failure, notes);
      outcome = RunMethods(used, methods, solver_options);
    }
  }
  if (!outcome.ok()) throw InputError(args.correspondences + ": " + outcome.failure);

  CalibrationReport report = BuildCalibrationReport(input.poses, used, outcome.results);
  report.source = args.correspondences;
  report.rejection = rejection;
  report.observability = spread;
  report.prior = prior;
  report.observability_note = observability_note;
  report.ground_truth = ground_truth;
  report.camera_frame = input.CameraFrame();
  for (const SolverResult& result : outcome.results) {
    if (!result.depth_from_laser.rotation.allFinite() ||
        !result.depth_from_laser.translation.allFinite()) {
      throw std::runtime_error("solver " + result.method +
                               " produced a non-finite transform; nothing written");
    }
  }
  // rt-depth's unit as a depth unit file, checked before anything is written.
  std::optional<DepthUnit> corrected;
  if (!args.depth_unit_out.empty()) {
    if (args.depth_unit.empty())
      throw InputError("--depth-unit-out: expected --depth-unit, the unit " + args.correspondences +
                       "'s depth was made with, to correct");
    const DepthUnit unit = ReadDepthUnitOfPlanes(args.depth_unit, input, args.correspondences);
    const SolverResult* depth = nullptr;
    for (const SolverResult& result : outcome.results)
      if (result.extras && result.extras->estimates.size() == 2 &&
          (result.method == "rt-depth" || (result.method == "auto" && !depth)))
        depth = &result;
    if (!depth)
      throw InputError(
          "--depth-unit-out: expected rt-depth among the methods (or auto choosing "
          "it): nothing estimated the unit");
    if (!depth->extras->determined)
      throw InputError("--depth-unit-out: " + depth->method +
                       "'s depth unit is undetermined by these poses: " + depth->extras->warning);
    corrected = CorrectedUnit(unit, depth->extras->estimates[0].value,
                              depth->extras->estimates[1].value, NominalBaselineFocal(input));
    corrected->source = "lkcalib calibrate (" + depth->method + ") from " + args.correspondences +
                        ", on " + args.depth_unit;
  }
  if (!args.output.empty()) WriteFileAtomically(args.output, FormatCalibrationYaml(report));
  if (corrected) WriteDepthUnit(args.depth_unit_out, *corrected);
  out << FormatTable(report);
  if (!args.output.empty()) out << "wrote " << args.output << "\n";
  if (corrected) out << "wrote " << args.depth_unit_out << "\n";
  return report;
}

}  // namespace lkcalib
