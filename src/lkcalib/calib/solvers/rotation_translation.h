// R & t refinement: Levenberg-Marquardt on R and t together with the orthogonal
// point-to-plane distance (the cost of the paper's Eq. 8 with R free), the rotation on
// a Ceres quaternion manifold. Also reports the 6x6 covariance of (rotation, t).
#pragma once

#include <vector>

#include "lkcalib/calib/solver.h"

namespace lkcalib {

class RotationTranslationSolver {
 public:
  static SolverSpec Spec();
  static SolverOutcome Solve(const std::vector<PoseObservation>& observations,
                             const RigidTransform& initial_depth_from_laser,
                             const SolverOptions& options);
};

}  // namespace lkcalib
