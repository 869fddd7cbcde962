// The fusion metrics (fusion/fusion_metrics.h) on hand-made scans whose every count is
// known: detection within the tolerance, false obstacles on any beam, the median with
// missed beams as infinite.
#include "lkcalib/fusion/fusion_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace lkcalib {
namespace {

const double kInf = std::numeric_limits<double>::infinity();

FusedScan Fused(const std::vector<double>& ranges) {
  FusedScan fused;
  fused.ranges = ranges;
  fused.depth_ranges = ranges;
  for (double r : ranges)
    fused.source.push_back(std::isfinite(r) ? RangeSource::kDepth : RangeSource::kNone);
  return fused;
}

TEST(MeasureDetection, CountsDetectionsFalseObstaclesAndTheMedian) {
  // Beams 0-3 on the furniture at 2 m; beam 4 on a wall (not counted) at 4 m; beam 5 free.
  const std::vector<std::optional<double>> truth = {2.0, 2.0, 2.0, 2.0, 4.0, std::nullopt};
  const std::vector<bool> counted = {true, true, true, true, false, false};
  LaserScanRecord laser;
  laser.ranges = {2.05, 2.5, std::nullopt, std::nullopt, 4.0, std::nullopt};
  // Fused: within 10 cm, within, 12 cm off, no return; 50 cm short of the wall (a false
  // obstacle); a return where there is nothing (another).
  const FusedScan fused = Fused({2.05, 1.95, 2.12, kInf, 3.5, 1.0});
  const DetectionMetrics m = MeasureDetection(truth, counted, laser, fused, 0.10);
  EXPECT_EQ(m.beams, 6);
  EXPECT_EQ(m.beams_with_obstacle, 4);
  EXPECT_EQ(m.detected_laser, 1);  // 2.05 only: 2.5 is 50 cm long
  EXPECT_EQ(m.detected_fused, 2);
  EXPECT_EQ(m.false_obstacle_beams, 2);
  ASSERT_EQ(m.fused_errors.size(), 4u);
  // Errors 0.05, 0.05, 0.12, inf: the median is (0.05 + 0.12) / 2.
  EXPECT_NEAR(m.MedianFusedError(), 0.085, 1e-12);
}

TEST(MeasureDetection, AddsOverPosesAndTheMedianIsInfiniteWhenMostAreMissed) {
  const std::vector<std::optional<double>> truth = {1.0, 1.0, 1.0};
  const std::vector<bool> counted = {true, true, true};
  LaserScanRecord laser;
  laser.ranges = {std::nullopt, std::nullopt, std::nullopt};
  DetectionMetrics total;
  total.Add(MeasureDetection(truth, counted, laser, Fused({1.0, kInf, kInf}), 0.10));
  total.Add(MeasureDetection(truth, counted, laser, Fused({kInf, kInf, 1.02}), 0.10));
  EXPECT_EQ(total.beams, 6);
  EXPECT_EQ(total.beams_with_obstacle, 6);
  EXPECT_EQ(total.detected_fused, 2);
  EXPECT_EQ(total.false_obstacle_beams, 0);
  EXPECT_TRUE(std::isinf(total.MedianFusedError()));
  EXPECT_TRUE(std::isnan(DetectionMetrics().MedianFusedError()));
}

}  // namespace
}  // namespace lkcalib
