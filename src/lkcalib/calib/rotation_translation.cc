#include "lkcalib/calib/rotation_translation.h"

#include "lkcalib/calib/ceres_common.h"

namespace lkcalib {

SolverResult RotationTranslationSolver::Solve(const std::vector<PoseObservation>& observations,
                                              const RigidTransform& initial_depth_from_laser,
                                              const SolverOptions& options) {
  return SolveRotationTranslation("rt", observations, initial_depth_from_laser, options,
                                  PoseMetric::kOrthogonal);
}

}  // namespace lkcalib
