// Beam-metric refinement (Dupont et al., the paper's ref. [12], "beam opt." in its
// Table 1): Levenberg-Marquardt on R and t minimising the squared distance along each
// laser ray between the measured point and the target plane (cost_functions/beam.h).
#pragma once

#include <vector>

#include "lkcalib/calib/solver.h"

namespace lkcalib {

class BeamSolver {
 public:
  static SolverSpec Spec();
  static SolverOutcome Solve(const std::vector<PoseObservation>& observations,
                             const RigidTransform& initial_depth_from_laser,
                             const SolverOptions& options);
};

}  // namespace lkcalib
