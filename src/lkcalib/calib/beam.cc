#include "lkcalib/calib/beam.h"

#include "lkcalib/calib/ceres_common.h"

namespace lkcalib {

SolverResult BeamSolver::Solve(const std::vector<PoseObservation>& observations,
                               const RigidTransform& initial_depth_from_laser,
                               const SolverOptions& options) {
  SolverOptions beam_options = options;
  beam_options.compute_covariance = false;
  return SolveRotationTranslation("beam", observations, initial_depth_from_laser, beam_options,
                                  PoseMetric::kBeam);
}

}  // namespace lkcalib
