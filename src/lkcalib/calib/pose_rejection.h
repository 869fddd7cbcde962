// Robust search for poses inconsistent with the rest (a mislabelled pose, a target
// moved between the depth frame and the scan): the generic robust estimation of
// robust_estimation.h over PoseModelEstimator, whose minimal sample is
// LinearSolver::kMinPoses poses, whose model is the linear solution of Eq. (5) refined by
// rt, and whose residual is a pose's RMS orthogonal error (metres).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "lkcalib/calib/robust_estimation.h"
#include "lkcalib/calib/solver.h"
#include "lkcalib/calib/solvers/linear.h"

namespace lkcalib {

class PoseModelEstimator {
 public:
  using Sample = PoseObservation;
  using Model = RigidTransform;
  static constexpr int kMinNumSamples = LinearSolver::kMinPoses;

  explicit PoseModelEstimator(const SolverOptions& options);
  // linear + rt on the subset (loose tolerances, no covariance); empty when degenerate.
  std::vector<Model> Estimate(const std::vector<Sample>& poses) const;
  // rt on the inliers from `start`, at the caller's tolerances.
  Model Refine(const std::vector<Sample>& poses, const Model& start) const;
  // Each pose's RMS orthogonal error (Eq. 3) under the model.
  std::vector<double> Residuals(const std::vector<Sample>& poses, const Model& model) const;

 private:
  SolverOptions subset_options_;
  SolverOptions refine_options_;
};

struct PoseRejectionResult {
  std::vector<int> inlier_ids;
  std::vector<int> rejected_ids;
  double threshold = 0.0;  // the threshold used, metres
  bool threshold_automatic = true;
  int subsets_tried = 0;
  bool subsets_exhaustive = false;
  std::vector<double> pose_rms;  // every pose, orthogonal, under the final inlier model (rt)
};

// Throws InputError on too few poses, bad options or when no model is found.
PoseRejectionResult RejectInconsistentPoses(const std::vector<PoseObservation>& observations,
                                            const RobustEstimationOptions& options,
                                            const SolverOptions& solver_options);

}  // namespace lkcalib
