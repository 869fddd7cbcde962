// The paper's Eq. (8): Levenberg-Marquardt on t alone, the rotation held at the linear
// solution's, minimising the orthogonal point-to-plane distance.
#pragma once

#include "lkcalib/calib/solver.h"

namespace lkcalib {

SolverSpec TranslationOnlySolverSpec();  // "t"

}  // namespace lkcalib
