#include "lkcalib/calib/pose_rejection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "lkcalib/calib/linear.h"
#include "lkcalib/calib/rotation_translation.h"
#include "lkcalib/common/error.h"

namespace lkcalib {
namespace {

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double BinomialOrInfinity(int n, int k) {
  double value = 1.0;
  for (int i = 1; i <= k; ++i) value = value * (n - k + i) / i;
  return value;
}

// Every k-subset of {0..n-1} in lexicographic order, or `count` seeded random ones.
std::vector<std::vector<int>> DrawSubsets(int n, int k, int max_subsets, std::uint64_t seed,
                                          bool* exhaustive) {
  std::vector<std::vector<int>> subsets;
  *exhaustive = BinomialOrInfinity(n, k) <= max_subsets;
  if (*exhaustive) {
    std::vector<int> subset(k);
    for (int i = 0; i < k; ++i) subset[i] = i;
    while (true) {
      subsets.push_back(subset);
      int i = k - 1;
      while (i >= 0 && subset[i] == n - k + i) --i;
      if (i < 0) break;
      ++subset[i];
      for (int j = i + 1; j < k; ++j) subset[j] = subset[j - 1] + 1;
    }
    return subsets;
  }
  // Partial Fisher-Yates with the generator's raw output (portable, unlike
  // std::uniform_int_distribution whose mapping differs between standard libraries).
  std::mt19937_64 rng(seed);
  std::vector<int> indices(n);
  for (int s = 0; s < max_subsets; ++s) {
    for (int i = 0; i < n; ++i) indices[i] = i;
    for (int i = 0; i < k; ++i) {
      const int j = i + static_cast<int>(rng() % static_cast<std::uint64_t>(n - i));
      std::swap(indices[i], indices[j]);
    }
    std::vector<int> subset(indices.begin(), indices.begin() + k);
    std::sort(subset.begin(), subset.end());
    subsets.push_back(subset);
  }
  return subsets;
}

std::vector<PoseObservation> Select(const std::vector<PoseObservation>& observations,
                                    const std::vector<int>& indices) {
  std::vector<PoseObservation> selected;
  selected.reserve(indices.size());
  for (int index : indices) selected.push_back(observations[index]);
  return selected;
}

std::vector<double> OrthogonalRms(const std::vector<PoseRms>& rms) {
  std::vector<double> values;
  values.reserve(rms.size());
  for (const PoseRms& pose : rms) values.push_back(pose.orthogonal);
  return values;
}

}  // namespace

bool PoseRejectionOptions::Check(std::string* error) const {
  if (threshold && !(*threshold > 0.0 && std::isfinite(*threshold))) {
    *error = "--threshold: expected a positive number of metres";
    return false;
  }
  if (!(threshold_factor > 0.0) || !(min_threshold >= 0.0) || max_subsets <= 0) {
    *error = "pose rejection options out of range";
    return false;
  }
  return true;
}

PoseRejectionResult RejectInconsistentPoses(const std::vector<PoseObservation>& observations,
                                            const PoseRejectionOptions& options,
                                            const SolverOptions& solver_options) {
  std::string error;
  if (!options.Check(&error)) throw InputError(error);
  const int m = static_cast<int>(observations.size());
  const int k = LinearSolver::kMinPoses;
  if (m <= k) {
    std::ostringstream message;
    message << "--reject-poses: " << m << " poses, need more than " << k
            << " to find inconsistent ones";
    throw InputError(message.str());
  }
  SolverOptions subset_options = solver_options;
  subset_options.compute_covariance = false;
  subset_options.max_iterations = std::min(subset_options.max_iterations, 50);
  subset_options.function_tolerance = 1e-10;
  subset_options.gradient_tolerance = 1e-12;
  subset_options.parameter_tolerance = 1e-10;

  PoseRejectionResult result;
  result.threshold_automatic = !options.threshold.has_value();
  const std::vector<std::vector<int>> subsets =
      DrawSubsets(m, k, options.max_subsets, options.seed, &result.subsets_exhaustive);

  double best_score = std::numeric_limits<double>::infinity();
  RigidTransform best_model;
  for (const std::vector<int>& subset : subsets) {
    const std::vector<PoseObservation> sample = Select(observations, subset);
    SolverResult model;
    try {
      const SolverResult linear = LinearSolver::Solve(sample);
      model = RotationTranslationSolver::Solve(sample, linear.depth_from_laser, subset_options);
    } catch (const InputError&) {
      continue;  // a degenerate subset gives no model
    }
    ++result.subsets_tried;
    const std::vector<double> rms =
        OrthogonalRms(ComputePoseRms(observations, model.depth_from_laser));
    double score = 0.0;
    if (options.threshold) {
      const double t2 = *options.threshold * *options.threshold;
      for (double value : rms) score += std::min(value * value, t2);
    } else {
      score = Median(rms);
    }
    if (std::isfinite(score) && score < best_score) {
      best_score = score;
      best_model = model.depth_from_laser;
    }
  }
  if (!std::isfinite(best_score)) {
    throw InputError("--reject-poses: no subset of " + std::to_string(k) +
                     " poses gives a usable model (poses degenerate)");
  }

  // Classify, refine on the inliers, re-classify until the inlier set is stable.
  std::vector<int> inliers;
  RigidTransform model = best_model;
  for (int round = 0; round < 20; ++round) {
    const std::vector<double> rms = OrthogonalRms(ComputePoseRms(observations, model));
    result.threshold = options.threshold
                           ? *options.threshold
                           : std::max(options.threshold_factor * Median(rms), options.min_threshold);
    std::vector<int> next;
    for (int j = 0; j < m; ++j) {
      if (rms[j] <= result.threshold) next.push_back(j);
    }
    if (static_cast<int>(next.size()) < k) {
      std::ostringstream message;
      message << "--reject-poses: only " << next.size() << " poses within the threshold "
              << result.threshold << " m, at least " << k << " needed";
      throw InputError(message.str());
    }
    if (next == inliers) break;
    inliers = next;
    const std::vector<PoseObservation> inlier_observations = Select(observations, inliers);
    SolverOptions refine_options = solver_options;
    refine_options.compute_covariance = false;
    model = RotationTranslationSolver::Solve(inlier_observations, model, refine_options)
                .depth_from_laser;
  }
  result.pose_rms = ComputePoseRms(observations, model);
  for (int j = 0; j < m; ++j) {
    const bool inlier = std::binary_search(inliers.begin(), inliers.end(), j);
    (inlier ? result.inlier_ids : result.rejected_ids).push_back(observations[j].id);
  }
  return result;
}

}  // namespace lkcalib
