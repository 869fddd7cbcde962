// The paper's Eq. (8): Levenberg-Marquardt on t alone, the rotation held at the linear
// solution's, minimising the orthogonal point-to-plane distance.
#pragma once

#include <vector>

#include "lkcalib/calib/solver.h"

namespace lkcalib {

class TranslationOnlySolver {
 public:
  static SolverSpec Spec();
  static SolverOutcome Solve(const std::vector<PoseObservation>& observations,
                             const RigidTransform& initial_depth_from_laser,
                             const SolverOptions& options);
};

}  // namespace lkcalib
