// The paper's linear solution: Eq. (5), the Kronecker system in the 9 entries of
// H = [r1 r2 t] (n^T H p~ = d for every laser point), then Eqs. (6)-(7) and the SVD
// projection of [h1 h2 h1 x h2] onto SO(3) with the det = +1 guard.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "lkcalib/calib/solver.h"

namespace lkcalib {

// The least-squares system of Eq. (5), compressed to three rows a pose (exactly the
// same normal equations as one row a point): A h ~ b, h = [h11 h12 h13 h21 ... h33].
struct LinearSystem {
  Eigen::Matrix<double, Eigen::Dynamic, 9> matrix;
  Eigen::VectorXd rhs;
};

LinearSystem BuildLinearSystem(const std::vector<PoseObservation>& observations);

// Needs at least kMinPoses poses whose system has full rank 9; otherwise fails, naming
// what is missing. Closed form: the initial transform and the options are not used.
class LinearSolver {
 public:
  static constexpr int kMinPoses = 5;
  static constexpr const char* kMinPosesWhy =
      "each laser segment gives 2 independent equations on the 9 entries of H, Eq. 5";
  static SolverOutcome Solve(const std::vector<PoseObservation>& observations,
                             const RigidTransform& initial_depth_from_laser,
                             const SolverOptions& options);
  static SolverSpec Spec();
  // H (row-major 3x3) -> depth_from_laser by Eqs. (6)-(7). With our Eq. (2) convention
  // H = [r1 r2 t], so t = h3: the paper's t = R h3 comes from writing H = R[e1 e2 t],
  // which contradicts its own Eq. (2); we keep Eq. (2).
  static RigidTransform TransformFromH(const Eigen::Matrix3d& h_matrix);
};

}  // namespace lkcalib
