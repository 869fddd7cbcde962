// The paper's constrained R & t refinement ("R & t opt." based on H, Section 2.3):
//   min over H  sum_j sum_i (n_j^T H p~_ij - d_j)^2
//   s.t. |h1| = |h2| = 1 and h1 . h2 = 0,
// solved with Ipopt over the 9 entries of H (exact first derivatives; exact or
// limited-memory Hessian), then R = [h1 h2 h1 x h2] and t = h3 by Eqs. (6)-(7).
// It minimises the same cost as RotationTranslationSolver, so the two must agree.
#pragma once

#include "lkcalib/calib/solver.h"

namespace lkcalib {

SolverSpec RotationTranslationIpoptSolverSpec();  // "rt-ipopt"

}  // namespace lkcalib
