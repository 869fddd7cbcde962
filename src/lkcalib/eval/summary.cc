#include "lkcalib/eval/summary.h"

#include <algorithm>
#include <cmath>

namespace lkcalib {

SummaryStatistics SummarizeAbsolute(const std::vector<double>& values) {
  SummaryStatistics stats;
  stats.count = static_cast<int>(values.size());
  if (values.empty()) return stats;
  stats.min = std::abs(values.front());
  stats.max = stats.min;
  double sum = 0.0;
  for (double value : values) {
    const double magnitude = std::abs(value);
    sum += magnitude;
    stats.min = std::min(stats.min, magnitude);
    stats.max = std::max(stats.max, magnitude);
  }
  stats.mean = sum / stats.count;
  if (stats.count > 1) {
    double squares = 0.0;  // two-pass for accuracy
    for (double value : values)
      squares += (std::abs(value) - stats.mean) * (std::abs(value) - stats.mean);
    stats.std_dev = std::sqrt(squares / (stats.count - 1));
  }
  return stats;
}

}  // namespace lkcalib
