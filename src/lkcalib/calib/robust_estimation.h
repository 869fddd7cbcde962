// Generic robust estimation over samples (COLMAP's optim/ransac.h shape): an Estimator
// with
//   using Sample, Model;
//   static constexpr int kMinNumSamples;
//   std::vector<Model> Estimate(const std::vector<Sample>&) const;   // empty: degenerate
//   Model Refine(const std::vector<Sample>&, const Model& start) const;
//   std::vector<double> Residuals(const std::vector<Sample>&, const Model&) const;
// Minimal subsets are drawn (all of them when there are few enough, otherwise a seeded
// sample); each model is scored over all samples by its residuals:
//   - MSAC, sum_j min(r_j^2, T^2), when the threshold T is given;
//   - LMedS, the median of r_j, when it is not; T is then
//     max(threshold_factor * median r, min_threshold).
// The best few models are each refined on their inliers and re-classified until stable;
// the one with the lowest MSAC cost at a common threshold wins.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "lkcalib/common/median.h"

namespace lkcalib {

struct RobustEstimationOptions {
  std::optional<double> threshold;  // residual above which a sample is an outlier
  double threshold_factor = 3.0;    // automatic threshold: this times the median residual
  double min_threshold = 0.005;     // automatic threshold never below this
  int max_subsets = 2000;           // enumerate every subset when there are no more than this
  int num_local_refinements = 8;    // best subset models refined on their inliers
  int max_refinement_rounds = 20;
  std::uint64_t seed = 0;  // for the sampled subsets
  bool Check(std::string* error) const;
};

template <typename Model>
struct RobustEstimationReport {
  bool success = false;
  std::string failure;            // why there is no model
  Model model{};                  // refined on the inliers
  std::vector<int> inliers;       // indices into the samples, ascending
  std::vector<double> residuals;  // every sample under the model
  double threshold = 0.0;         // the threshold used
  int subsets_tried = 0;          // that gave a model
  bool subsets_exhaustive = false;
};

namespace robust_internal {

double MsacCost(const std::vector<double>& residuals, double threshold);
// Every k-subset of {0..n-1} in lexicographic order when there are at most max_subsets,
// otherwise max_subsets seeded random ones.
std::vector<std::vector<int>> DrawSubsets(int n, int k, int max_subsets, std::uint64_t seed,
                                          bool* exhaustive);

}  // namespace robust_internal

template <typename Estimator>
RobustEstimationReport<typename Estimator::Model> EstimateRobustly(
    const std::vector<typename Estimator::Sample>& samples, const Estimator& estimator,
    const RobustEstimationOptions& options) {
  using Model = typename Estimator::Model;
  using Sample = typename Estimator::Sample;
  using robust_internal::MsacCost;
  RobustEstimationReport<Model> report;
  const int n = static_cast<int>(samples.size());
  const int k = Estimator::kMinNumSamples;
  auto select = [&samples](const std::vector<int>& indices) {
    std::vector<Sample> selected;
    selected.reserve(indices.size());
    for (int index : indices) selected.push_back(samples[index]);
    return selected;
  };
  auto threshold_for = [&options](const std::vector<double>& residuals) {
    return options.threshold
               ? *options.threshold
               : std::max(options.threshold_factor * Median(residuals), options.min_threshold);
  };

  std::vector<std::pair<double, Model>> candidates;  // (score, model)
  for (const std::vector<int>& subset : robust_internal::DrawSubsets(
           n, k, options.max_subsets, options.seed, &report.subsets_exhaustive)) {
    const std::vector<Model> models = estimator.Estimate(select(subset));
    if (models.empty()) continue;  // a degenerate subset gives no model
    ++report.subsets_tried;
    for (const Model& model : models) {
      const std::vector<double> residuals = estimator.Residuals(samples, model);
      const double score =
          options.threshold ? MsacCost(residuals, *options.threshold) : Median(residuals);
      if (std::isfinite(score)) candidates.emplace_back(score, model);
    }
  }
  if (candidates.empty()) {
    report.failure = "no subset of " + std::to_string(k) + " gives a usable model (degenerate)";
    return report;
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });

  // Local optimisation of the best few: the best-scoring subset model can sit in a basin
  // that bends to fit an outlier. Each is refined on its inliers until they are stable.
  double best_cost = std::numeric_limits<double>::infinity();
  double reference_threshold = options.threshold.value_or(0.0);
  const int num_local = std::min<int>(options.num_local_refinements, candidates.size());
  for (int c = 0; c < num_local; ++c) {
    Model model = candidates[c].second;
    std::vector<int> inliers;
    std::vector<double> residuals;
    double threshold = 0.0;
    bool enough = true;
    for (int round = 0; round < options.max_refinement_rounds; ++round) {
      residuals = estimator.Residuals(samples, model);
      threshold = threshold_for(residuals);
      std::vector<int> next;
      for (int j = 0; j < n; ++j) {
        if (residuals[j] <= threshold) next.push_back(j);
      }
      if (static_cast<int>(next.size()) < k) {
        enough = false;
        break;
      }
      if (next == inliers) break;
      inliers = next;
      model = estimator.Refine(select(inliers), model);
    }
    if (!enough) continue;
    if (reference_threshold == 0.0) reference_threshold = threshold;
    const double cost = MsacCost(residuals, reference_threshold);
    if (cost < best_cost) {
      best_cost = cost;
      report.success = true;
      report.model = model;
      report.inliers = inliers;
      report.residuals = residuals;
      report.threshold = threshold;
    }
  }
  if (!report.success) {
    report.failure = "no model keeps " + std::to_string(k) + " samples within its threshold";
  }
  return report;
}

}  // namespace lkcalib
