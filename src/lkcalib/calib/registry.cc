#include "lkcalib/calib/registry.h"

#include <algorithm>
#include <sstream>

#include "lkcalib/calib/solvers/beam.h"
#include "lkcalib/calib/solvers/linear.h"
#include "lkcalib/calib/solvers/rotation_translation.h"
#include "lkcalib/calib/solvers/rotation_translation_depth.h"
#include "lkcalib/calib/solvers/rotation_translation_ipopt.h"
#include "lkcalib/calib/solvers/translation_only.h"
#include "lkcalib/common/error.h"

namespace lkcalib {

// Adding a solver: its file pair in calib/solvers/ (a class with Solve and Spec), one
// line here, one test in tests/calib/solvers/ (README, "Adding a solver").
const std::vector<SolverSpec>& SolverTable() {
  static const std::vector<SolverSpec> table = {
      LinearSolver::Spec(),
      TranslationOnlySolver::Spec(),
      RotationTranslationSolver::Spec(),
#ifdef LKCALIB_HAVE_IPOPT
      RotationTranslationIpoptSolver::Spec(),
#else
      {"rt-ipopt", "R & t opt. (Ipopt, H)", true, false, nullptr,
       "Ipopt not found at configure time"},
#endif
      BeamSolver::Spec(),
      RotationTranslationDepthSolver::Spec(),
  };
  return table;
}

const SolverSpec* FindSolver(const std::string& name) {
  for (const SolverSpec& spec : SolverTable()) {
    if (spec.name == name) return &spec;
  }
  return nullptr;
}

std::vector<std::string> AvailableMethodNames() {
  std::vector<std::string> names;
  for (const SolverSpec& spec : SolverTable()) {
    if (spec.available()) names.emplace_back(spec.name);
  }
  return names;
}

std::string MethodNamesText() {
  std::string names;
  for (const SolverSpec& spec : SolverTable()) {
    names += (names.empty() ? "" : ", ") + std::string(spec.name);
  }
  return names;
}

DepthCameraFilter KeepMethodsWithoutDepthCamera(bool all_requested,
                                                std::vector<std::string>* methods) {
  DepthCameraFilter filter;
  std::vector<std::string> kept;
  for (const std::string& method : *methods) {
    const SolverSpec* spec = FindSolver(method);
    if (spec == nullptr || !spec->needs_depth_camera) {
      kept.push_back(method);
    } else if (all_requested) {
      filter.dropped.push_back(method);
    } else if (filter.refused.empty()) {
      filter.refused = method;
    }
  }
  if (filter.refused.empty()) *methods = kept;
  return filter;
}

std::vector<std::string> ParseMethodList(const std::string& list, const std::string& field) {
  if (list == "all") return AvailableMethodNames();
  std::vector<std::string> requested;
  std::stringstream stream(list);
  std::string item;
  while (std::getline(stream, item, ',')) {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (item.empty()) continue;
    const SolverSpec* spec = FindSolver(item);
    if (spec == nullptr) {
      throw InputError(field + ": unknown method '" + item +
                       "', expected 'all' or a comma-separated list of " + MethodNamesText());
    }
    if (!spec->available()) {
      throw InputError(field + ": method '" + item + "' was not built (" + spec->not_built_reason +
                       ")");
    }
    if (std::find(requested.begin(), requested.end(), item) == requested.end()) {
      requested.push_back(item);
    }
  }
  if (requested.empty()) throw InputError(field + ": expected at least one method");
  std::vector<std::string> ordered;  // table order, whatever order they were asked in
  for (const SolverSpec& spec : SolverTable()) {
    if (std::find(requested.begin(), requested.end(), spec.name) != requested.end()) {
      ordered.emplace_back(spec.name);
    }
  }
  return ordered;
}

MethodsOutcome RunMethods(const std::vector<PoseObservation>& observations,
                          const std::vector<std::string>& methods, const SolverOptions& options) {
  MethodsOutcome outcome;
  std::string error;
  if (!options.Check(&error)) {
    outcome.failure = "solver options: " + error;
    return outcome;
  }
  std::vector<const SolverSpec*> specs;
  bool needs_start = false;
  for (const std::string& method : methods) {
    const SolverSpec* spec = FindSolver(method);
    if (spec == nullptr || !spec->available()) {
      outcome.failure = "method '" + method + "' is unknown or was not built";
      outcome.failed_method = method;
      return outcome;
    }
    needs_start = needs_start || spec->needs_initial;
    specs.push_back(spec);
  }
  RigidTransform start;
  std::optional<SolverResult> linear;
  if (needs_start) {
    SolverOutcome linear_outcome = LinearSolver::Solve(observations, start, options);
    if (!linear_outcome.ok()) {
      outcome.failure = linear_outcome.failure;
      outcome.failed_method = "linear";
      return outcome;
    }
    linear = std::move(linear_outcome.result);
    start = linear->depth_from_laser;
  }
  for (const SolverSpec* spec : specs) {
    if (linear && spec->solve == &LinearSolver::Solve) {
      outcome.results.push_back(*linear);
      continue;
    }
    SolverOutcome method = spec->solve(observations, start, options);
    if (!method.ok()) {
      outcome.results.clear();
      outcome.failure = method.failure;
      outcome.failed_method = spec->name;
      return outcome;
    }
    outcome.results.push_back(std::move(*method.result));
  }
  return outcome;
}

}  // namespace lkcalib
