// The solver registry: every method of the paper by name, run in one call. The
// nonlinear methods start from the linear solution (Section 2.3).
//   linear   Eq. (5)-(7)             t         Eq. (8), R fixed
//   rt       LM on R and t (Ceres)   rt-ipopt  constrained H (Ipopt)
//   beam     LM on R and t, beam metric of Dupont et al.
#pragma once

#include <string>
#include <vector>

#include "lkcalib/calib/types.h"

namespace lkcalib {

// All method names in the paper's order, including ones not built here.
const std::vector<std::string>& AllMethodNames();
// Whether the method was built (rt-ipopt needs Ipopt).
bool IsMethodAvailable(const std::string& method);
// The methods built here, in the paper's order.
std::vector<std::string> AvailableMethodNames();

// Parses "all" or a comma-separated list; throws InputError naming an unknown or
// unavailable method.
std::vector<std::string> ParseMethodList(const std::string& list);

// Runs `linear` and then each requested method from it; returns the requested ones in
// the paper's order. Throws InputError when the linear system is degenerate.
std::vector<SolverResult> RunMethods(const std::vector<PoseObservation>& observations,
                                     const std::vector<std::string>& methods,
                                     const SolverOptions& options);

}  // namespace lkcalib
