// Small scene helpers shared by the calib tests (the generator itself is
// calib/synthetic_correspondences.h, used by the benchmarks and the CLI too).
#pragma once

#include <stdexcept>

#include "lkcalib/calib/registry.h"
#include "lkcalib/calib/solver.h"
#include "lkcalib/geometry/rigid_transform.h"
#include "lkcalib/synthetic/synthetic_correspondences.h"

namespace lkcalib {

inline SyntheticOptions ExactOptions(std::uint64_t seed = 1) {
  SyntheticOptions options;
  options.seed = seed;
  return options;
}

inline SyntheticOptions NoisyOptions(std::uint64_t seed = 1) {
  SyntheticOptions options;
  options.seed = seed;
  options.range_noise = 0.01;
  options.normal_noise_deg = 1.0;
  options.distance_noise = 0.005;
  return options;
}

// The result of a solver expected to succeed; throws (failing the test) otherwise.
inline SolverResult Ok(const SolverOutcome& outcome) {
  if (!outcome.ok()) throw std::runtime_error("solver failed: " + outcome.failure);
  return *outcome.result;
}
inline std::vector<SolverResult> Ok(const MethodsOutcome& outcome) {
  if (!outcome.ok()) throw std::runtime_error("solvers failed: " + outcome.failure);
  return outcome.results;
}

inline double TranslationError(const RigidTransform& a, const RigidTransform& b) {
  return (a.translation - b.translation).norm();
}

inline double RotationError(const RigidTransform& a, const RigidTransform& b) {
  return RotationAngleBetween(a.rotation, b.rotation);
}

}  // namespace lkcalib
