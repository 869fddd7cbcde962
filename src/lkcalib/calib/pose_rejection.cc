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

double MsacCost(const std::vector<double>& rms, double threshold) {
  double cost = 0.0;
  for (double value : rms) cost += std::min(value * value, threshold * threshold);
  return cost;
}

struct LocalResult {
  std::vector<int> inliers;  // indices into the observations
  RigidTransform model;
  double threshold = 0.0;
  std::vector<double> rms;  // every pose under the model
};

// Classify the poses, refine rt on the inliers, re-classify until the inlier set is
// stable. Empty when fewer than kMinPoses poses stay within the threshold.
std::optional<LocalResult> RefineOnInliers(const std::vector<PoseObservation>& observations,
                                           const RigidTransform& start,
                                           const PoseRejectionOptions& options,
                                           const SolverOptions& refine_options) {
  LocalResult local;
  local.model = start;
  for (int round = 0; round < 20; ++round) {
    local.rms = OrthogonalRms(ComputePoseRms(observations, local.model));
    local.threshold = options.threshold ? *options.threshold
                                        : std::max(options.threshold_factor * Median(local.rms),
                                                   options.min_threshold);
    std::vector<int> next;
    for (int j = 0; j < static_cast<int>(observations.size()); ++j) {
      if (local.rms[j] <= local.threshold) next.push_back(j);
    }
    if (static_cast<int>(next.size()) < LinearSolver::kMinPoses) return std::nullopt;
    if (next == local.inliers) break;
    local.inliers = next;
    local.model = RotationTranslationSolver::Solve(Select(observations, local.inliers), local.model,
                                                   refine_options)
                      .depth_from_laser;
  }
  return local;
}

}  // namespace

bool PoseRejectionOptions::Check(std::string* error) const {
  if (threshold && !(*threshold > 0.0 && std::isfinite(*threshold))) {
    *error = "--threshold: expected a positive number of metres";
    return false;
  }
  if (!(threshold_factor > 0.0) || !(min_threshold >= 0.0) || max_subsets <= 0 ||
      num_local_refinements <= 0) {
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

  std::vector<std::pair<double, RigidTransform>> candidates;  // (score, model)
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
    const double score = options.threshold ? MsacCost(rms, *options.threshold) : Median(rms);
    if (std::isfinite(score)) candidates.emplace_back(score, model.depth_from_laser);
  }
  if (candidates.empty()) {
    throw InputError("--reject-poses: no subset of " + std::to_string(k) +
                     " poses gives a usable model (poses degenerate)");
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });

  // Local optimisation of the best few: the best-scoring subset model can sit in a
  // basin that bends to fit a bad pose. Each is refined on its inliers; the winner is
  // the one with the lowest MSAC cost at one common threshold (given, or the best
  // candidate's automatic one).
  SolverOptions refine_options = solver_options;
  refine_options.compute_covariance = false;
  std::optional<LocalResult> best;
  double best_cost = std::numeric_limits<double>::infinity();
  double reference_threshold = options.threshold.value_or(0.0);
  const int num_local = std::min<int>(options.num_local_refinements, candidates.size());
  for (int c = 0; c < num_local; ++c) {
    const std::optional<LocalResult> local =
        RefineOnInliers(observations, candidates[c].second, options, refine_options);
    if (!local) continue;
    if (reference_threshold == 0.0) reference_threshold = local->threshold;
    const double cost = MsacCost(local->rms, reference_threshold);
    if (cost < best_cost) {
      best_cost = cost;
      best = local;
    }
  }
  if (!best) {
    std::ostringstream message;
    message << "--reject-poses: no model keeps " << k << " poses within its threshold";
    throw InputError(message.str());
  }
  result.threshold = best->threshold;
  result.pose_rms = ComputePoseRms(observations, best->model);
  for (int j = 0; j < m; ++j) {
    const bool inlier = std::binary_search(best->inliers.begin(), best->inliers.end(), j);
    (inlier ? result.inlier_ids : result.rejected_ids).push_back(observations[j].id);
  }
  return result;
}

}  // namespace lkcalib
