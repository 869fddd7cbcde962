// R & t refinement, Levenberg-Marquardt on R and t together (the rotation on a Ceres
// quaternion manifold), started from the linear solution, with two metrics:
//   rt    the orthogonal point-to-plane distance (the paper's Eq. 8 with R free), which
//         also reports the 6x6 covariance of (rotation, t);
//   beam  the squared distance along each laser ray between the measured point and the
//         target plane (Dupont et al., the paper's ref. [12], "beam opt." in its Table 1;
//         cost_functions/beam.h).
#pragma once

#include "lkcalib/calib/solver.h"

namespace lkcalib {

SolverSpec RotationTranslationSolverSpec();  // "rt"
SolverSpec BeamSolverSpec();                 // "beam"

}  // namespace lkcalib
