#include "lkcalib/eval/kruskal_wallis.h"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <numeric>
#include <string>

#include "lkcalib/common/error.h"

namespace lkcalib {

KruskalWallisResult KruskalWallis(const std::vector<std::vector<double>>& groups) {
  if (groups.size() < 2) throw InputError("Kruskal-Wallis: expected at least two groups");
  struct Entry {
    double value;
    int group;
  };
  std::vector<Entry> all;
  for (size_t g = 0; g < groups.size(); ++g) {
    if (groups[g].empty())
      throw InputError("Kruskal-Wallis: group " + std::to_string(g) +
                       " is empty, expected at least one value");
    for (double value : groups[g]) all.push_back({value, static_cast<int>(g)});
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const Entry& a, const Entry& b) { return a.value < b.value; });
  const double n = static_cast<double>(all.size());
  std::vector<double> rank_sums(groups.size(), 0.0);
  double tie_term = 0.0;  // sum of t^3 - t over tie groups
  for (size_t i = 0; i < all.size();) {
    size_t j = i;
    while (j < all.size() && all[j].value == all[i].value) ++j;
    const double t = static_cast<double>(j - i);
    const double average_rank =
        0.5 * (static_cast<double>(i + 1) + static_cast<double>(j));  // 1-based
    for (size_t k = i; k < j; ++k) rank_sums[all[k].group] += average_rank;
    tie_term += t * t * t - t;
    i = j;
  }
  double sum = 0.0;
  for (size_t g = 0; g < groups.size(); ++g) sum += rank_sums[g] * rank_sums[g] / groups[g].size();
  KruskalWallisResult result;
  result.degrees_of_freedom = static_cast<int>(groups.size()) - 1;
  const double correction = 1.0 - tie_term / (n * n * n - n);
  if (correction <= 0.0) return result;  // every value equal: no evidence of difference
  result.h = (12.0 / (n * (n + 1.0)) * sum - 3.0 * (n + 1.0)) / correction;
  result.h = std::max(0.0, result.h);
  const boost::math::chi_squared distribution(result.degrees_of_freedom);
  result.p = boost::math::cdf(boost::math::complement(distribution, result.h));
  return result;
}

}  // namespace lkcalib
