#include "lkcalib/calib/registry.h"

#include <algorithm>
#include <sstream>

#include "lkcalib/calib/beam.h"
#include "lkcalib/calib/linear.h"
#include "lkcalib/calib/rotation_translation.h"
#include "lkcalib/calib/translation_only.h"
#include "lkcalib/common/error.h"
#ifdef LKCALIB_HAVE_IPOPT
#include "lkcalib/calib/rotation_translation_ipopt.h"
#endif

namespace lkcalib {

const std::vector<std::string>& AllMethodNames() {
  static const std::vector<std::string> names = {"linear", "t", "rt", "rt-ipopt", "beam"};
  return names;
}

bool IsMethodAvailable(const std::string& method) {
#ifndef LKCALIB_HAVE_IPOPT
  if (method == "rt-ipopt") return false;
#endif
  const auto& names = AllMethodNames();
  return std::find(names.begin(), names.end(), method) != names.end();
}

std::vector<std::string> AvailableMethodNames() {
  std::vector<std::string> names;
  for (const std::string& name : AllMethodNames()) {
    if (IsMethodAvailable(name)) names.push_back(name);
  }
  return names;
}

std::vector<std::string> ParseMethodList(const std::string& list) {
  if (list == "all") return AvailableMethodNames();
  std::vector<std::string> requested;
  std::stringstream stream(list);
  std::string item;
  while (std::getline(stream, item, ',')) {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (item.empty()) continue;
    const auto& names = AllMethodNames();
    if (std::find(names.begin(), names.end(), item) == names.end()) {
      throw InputError("--methods: unknown method '" + item +
                       "', expected 'all' or a comma-separated list of linear, t, rt, rt-ipopt, "
                       "beam");
    }
    if (!IsMethodAvailable(item)) {
      throw InputError("--methods: method '" + item +
                       "' was not built (Ipopt not found at configure time)");
    }
    if (std::find(requested.begin(), requested.end(), item) == requested.end()) {
      requested.push_back(item);
    }
  }
  if (requested.empty()) throw InputError("--methods: expected at least one method");
  // Paper order, whatever order they were asked in.
  std::vector<std::string> ordered;
  for (const std::string& name : AllMethodNames()) {
    if (std::find(requested.begin(), requested.end(), name) != requested.end()) {
      ordered.push_back(name);
    }
  }
  return ordered;
}

std::vector<SolverResult> RunMethods(const std::vector<PoseObservation>& observations,
                                     const std::vector<std::string>& methods,
                                     const SolverOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw InputError("solver options: " + error);
  const SolverResult linear = LinearSolver::Solve(observations);
  const RigidTransform& initial = linear.depth_from_laser;
  std::vector<SolverResult> results;
  for (const std::string& method : methods) {
    if (method == "linear") {
      results.push_back(linear);
    } else if (method == "t") {
      results.push_back(TranslationOnlySolver::Solve(observations, initial, options));
    } else if (method == "rt") {
      results.push_back(RotationTranslationSolver::Solve(observations, initial, options));
    } else if (method == "rt-ipopt") {
#ifdef LKCALIB_HAVE_IPOPT
      results.push_back(RotationTranslationIpoptSolver::Solve(observations, initial, options));
#else
      throw InputError("method rt-ipopt was not built (Ipopt not found at configure time)");
#endif
    } else if (method == "beam") {
      results.push_back(BeamSolver::Solve(observations, initial, options));
    } else {
      throw InputError("unknown method '" + method + "'");
    }
  }
  return results;
}

}  // namespace lkcalib
