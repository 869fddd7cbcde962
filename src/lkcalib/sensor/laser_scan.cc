#include "lkcalib/sensor/laser_scan.h"

#include <algorithm>

namespace lkcalib {

LaserScanRecord MedianScan(const std::vector<LaserScanRecord>& scans) {
  if (scans.empty()) return {};
  LaserScanRecord median = scans.front();
  for (size_t i = 0; i < median.ranges.size(); ++i) {
    std::vector<double> values;
    for (const LaserScanRecord& scan : scans) {
      if (i < scan.ranges.size() && scan.ranges[i]) values.push_back(*scan.ranges[i]);
    }
    median.intensities[i].reset();
    if (values.empty()) {
      median.ranges[i].reset();
      continue;
    }
    std::sort(values.begin(), values.end());
    const size_t n = values.size();
    median.ranges[i] = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  }
  return median;
}

}  // namespace lkcalib
