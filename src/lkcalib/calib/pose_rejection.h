// Robust search for poses inconsistent with the rest (a mislabelled pose, a target
// moved between the depth frame and the scan). Subsets of LinearSolver::kMinPoses poses
// are drawn (all of them when there are few enough, otherwise a seeded sample); each
// gives a model by the linear solution of Eq. (5) refined by rt on the subset, scored
// over all poses by their RMS orthogonal error:
//   - MSAC, sum_j min(rms_j^2, T^2), when the threshold T is given;
//   - LMedS, the median of rms_j, when it is not; T is then
//     max(threshold_factor * median rms, min_threshold).
// The best few models are each refined with rt on their inliers and re-classified until
// stable; the one with the lowest MSAC cost at a common threshold wins.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "lkcalib/calib/types.h"
#include "lkcalib/eval/metrics.h"

namespace lkcalib {

struct PoseRejectionOptions {
  std::optional<double> threshold;  // per-pose RMS orthogonal error, metres
  double threshold_factor = 3.0;    // automatic threshold: this times the median pose RMS
  double min_threshold = 0.005;     // automatic threshold never below this, metres
  int max_subsets = 2000;           // enumerate every subset when there are no more than this
  int num_local_refinements = 8;    // best subset models refined on their inliers
  std::uint64_t seed = 0;           // for the sampled subsets
  bool Check(std::string* error) const;
};

struct PoseRejectionResult {
  std::vector<int> inlier_ids;
  std::vector<int> rejected_ids;
  double threshold = 0.0;  // the threshold used, metres
  bool threshold_automatic = true;
  int subsets_tried = 0;
  bool subsets_exhaustive = false;
  std::vector<PoseRms> pose_rms;  // every pose, under the final inlier model (rt)
};

PoseRejectionResult RejectInconsistentPoses(const std::vector<PoseObservation>& observations,
                                            const PoseRejectionOptions& options,
                                            const SolverOptions& solver_options);

}  // namespace lkcalib
