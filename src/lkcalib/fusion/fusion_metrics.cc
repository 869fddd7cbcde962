#include "lkcalib/fusion/fusion_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lkcalib {

double DetectionMetrics::MedianFusedError() const {
  if (fused_errors.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> sorted = fused_errors;
  std::sort(sorted.begin(), sorted.end());
  const size_t n = sorted.size();
  return n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
}

void DetectionMetrics::Add(const DetectionMetrics& other) {
  beams_with_obstacle += other.beams_with_obstacle;
  detected_laser += other.detected_laser;
  detected_fused += other.detected_fused;
  false_obstacle_beams += other.false_obstacle_beams;
  beams += other.beams;
  fused_errors.insert(fused_errors.end(), other.fused_errors.begin(), other.fused_errors.end());
}

DetectionMetrics MeasureDetection(const std::vector<std::optional<double>>& truth,
                                  const std::vector<bool>& counted, const LaserScanRecord& laser,
                                  const FusedScan& fused, double tolerance) {
  const double inf = std::numeric_limits<double>::infinity();
  DetectionMetrics metrics;
  metrics.beams = static_cast<int>(truth.size());
  for (size_t i = 0; i < truth.size(); ++i) {
    const double d = i < fused.ranges.size() ? fused.ranges[i] : inf;
    if (std::isfinite(d) && (!truth[i] || d < *truth[i] - tolerance)) {
      ++metrics.false_obstacle_beams;
    }
    if (!truth[i] || i >= counted.size() || !counted[i]) continue;
    ++metrics.beams_with_obstacle;
    const double l = i < laser.ranges.size() && laser.ranges[i] ? *laser.ranges[i] : inf;
    if (std::abs(l - *truth[i]) <= tolerance) ++metrics.detected_laser;
    const double error = std::isfinite(d) ? std::abs(d - *truth[i]) : inf;
    if (error <= tolerance) ++metrics.detected_fused;
    metrics.fused_errors.push_back(error);
  }
  return metrics;
}

}  // namespace lkcalib
