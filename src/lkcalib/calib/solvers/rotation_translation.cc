#include "lkcalib/calib/solvers/rotation_translation.h"

#include "lkcalib/calib/ceres_common.h"

namespace lkcalib {

SolverSpec RotationTranslationSolver::Spec() {
  return {"rt", "R & t opt.", /*needs_initial=*/true, /*needs_depth_camera=*/false, &Solve};
}

SolverOutcome RotationTranslationSolver::Solve(const std::vector<PoseObservation>& observations,
                                               const RigidTransform& initial_depth_from_laser,
                                               const SolverOptions& options) {
  return SolverOutcome::Success(
      SolveRotationTranslation("rt", observations, initial_depth_from_laser, options,
                               PoseMetric::kOrthogonal, options.rt.compute_covariance));
}

}  // namespace lkcalib
