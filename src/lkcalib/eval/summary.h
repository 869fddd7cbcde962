// The statistics of the paper's Table 1: mean, standard deviation, minimum and maximum
// of the absolute reprojection errors of one method in one metric.
#pragma once

#include <vector>

#include "lkcalib/common/median.h"

namespace lkcalib {

struct SummaryStatistics {
  int count = 0;
  double mean = 0.0;
  double std_dev = 0.0;  // sample standard deviation (N - 1); 0 for fewer than 2 values
  double min = 0.0;
  double max = 0.0;
};

// Statistics of |value| over the values.
SummaryStatistics SummarizeAbsolute(const std::vector<double>& values);

}  // namespace lkcalib
