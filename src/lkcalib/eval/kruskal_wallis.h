// Kruskal-Wallis H test (the paper's Tables 2 and 3): H with the correction for ties
// and its chi-squared p-value with k - 1 degrees of freedom (Boost.Math).
#pragma once

#include <vector>

namespace lkcalib {

struct KruskalWallisResult {
  double h = 0.0;
  double p = 1.0;
  int degrees_of_freedom = 0;
};

// At least two groups, each non-empty; all values finite. Identical values everywhere
// (no spread at all) give H = 0, p = 1.
KruskalWallisResult KruskalWallis(const std::vector<std::vector<double>>& groups);

}  // namespace lkcalib
