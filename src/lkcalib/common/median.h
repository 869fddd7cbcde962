// The medians of lkcalib, one place for every module (no library below this one).
//   Median       the sample median: the middle value, or the mean of the two middle values
//                of an even-sized sample (eval's summaries, RANSAC's thresholds);
//   UpperMedian  the upper of the two middle values: always one of the samples (a scan's
//                angular step, which must be one of its gaps).
// Both take the sample by value (they reorder it) and are 0 on an empty one.
#pragma once

#include <algorithm>
#include <vector>

namespace lkcalib {

inline double UpperMedian(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

inline double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  const double upper = *middle;
  if (values.size() % 2 == 1) return upper;
  return 0.5 * (*std::max_element(values.begin(), middle) + upper);
}

}  // namespace lkcalib
