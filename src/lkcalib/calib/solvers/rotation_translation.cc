#include "lkcalib/calib/solvers/rotation_translation.h"

#include "lkcalib/calib/ceres_common.h"

namespace lkcalib {
namespace {

// Three poses: six unknowns, and a laser line lying in a plane gives two equations.
constexpr int kMinPoses = 3;
constexpr const char* kMinPosesWhy = "6 unknowns; a laser line in a plane gives 2 equations";

SolverOutcome SolveOrthogonal(const std::vector<PoseObservation>& observations,
                              const RigidTransform& initial_depth_from_laser,
                              const SolverOptions& options) {
  return SolverOutcome::Success(
      SolveRotationTranslation("rt", observations, initial_depth_from_laser, options,
                               PoseMetric::kOrthogonal, options.rt.compute_covariance));
}

SolverOutcome SolveBeam(const std::vector<PoseObservation>& observations,
                        const RigidTransform& initial_depth_from_laser,
                        const SolverOptions& options) {
  return SolverOutcome::Success(SolveRotationTranslation(
      "beam", observations, initial_depth_from_laser, options, PoseMetric::kBeam,
      /*compute_covariance=*/false));
}

}  // namespace

SolverSpec RotationTranslationSolverSpec() {
  return {"rt",
          "R & t opt.",
          kMinPoses,
          kMinPosesWhy,
          /*needs_initial=*/true,
          /*needs_depth_camera=*/false,
          &SolveOrthogonal};
}

SolverSpec BeamSolverSpec() {
  return {"beam",
          "beam opt.",
          kMinPoses,
          kMinPosesWhy,
          /*needs_initial=*/true,
          /*needs_depth_camera=*/false,
          &SolveBeam};
}

}  // namespace lkcalib
