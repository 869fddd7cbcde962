#include "lkcalib/calib/robust_estimation.h"

namespace lkcalib {

bool RobustEstimationOptions::Check(std::string* error) const {
  if (threshold && !(*threshold > 0.0 && std::isfinite(*threshold))) {
    *error = "threshold: expected a positive number of metres";
    return false;
  }
  if (!(threshold_factor > 0.0) || !(min_threshold >= 0.0) || max_subsets <= 0 ||
      num_local_refinements <= 0 || max_refinement_rounds <= 0) {
    *error =
        "expected threshold_factor > 0, min_threshold >= 0, max_subsets > 0, "
        "num_local_refinements > 0, max_refinement_rounds > 0";
    return false;
  }
  return true;
}

namespace robust_internal {

double MsacCost(const std::vector<double>& residuals, double threshold) {
  double cost = 0.0;
  for (double value : residuals) cost += std::min(value * value, threshold * threshold);
  return cost;
}

namespace {

double BinomialOrInfinity(int n, int k) {
  double value = 1.0;
  for (int i = 1; i <= k; ++i) value = value * (n - k + i) / i;
  return value;
}

}  // namespace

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

}  // namespace robust_internal
}  // namespace lkcalib
