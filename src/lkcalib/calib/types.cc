#include "lkcalib/calib/types.h"

namespace lkcalib {

bool SolverOptions::Check(std::string* error) const {
  if (max_iterations <= 0) {
    *error = "max_iterations must be positive";
    return false;
  }
  if (!(function_tolerance >= 0.0) || !(gradient_tolerance >= 0.0) ||
      !(parameter_tolerance >= 0.0)) {
    *error = "tolerances must be non-negative numbers";
    return false;
  }
  return true;
}

int CountPoints(const std::vector<PoseObservation>& observations) {
  int count = 0;
  for (const PoseObservation& observation : observations) {
    count += static_cast<int>(observation.points_in_laser.size());
  }
  return count;
}

}  // namespace lkcalib
