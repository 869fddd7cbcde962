#include "lkcalib/calib/solvers/beam.h"

#include "lkcalib/calib/ceres_common.h"

namespace lkcalib {

SolverSpec BeamSolver::Spec() {
  return {"beam", "beam opt.", /*needs_initial=*/true, /*needs_depth_camera=*/false, &Solve};
}

SolverOutcome BeamSolver::Solve(const std::vector<PoseObservation>& observations,
                                const RigidTransform& initial_depth_from_laser,
                                const SolverOptions& options) {
  return SolverOutcome::Success(SolveRotationTranslation(
      "beam", observations, initial_depth_from_laser, options, PoseMetric::kBeam,
      /*compute_covariance=*/false));
}

}  // namespace lkcalib
