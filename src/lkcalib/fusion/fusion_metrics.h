// How well a scan finds the obstacles of a scene with ground truth (issue 13's metrics):
// per beam the true obstacle range (sim/simulator.h, TrueObstacleRanges) and whether that
// obstacle is one the scenario is about (its furniture: a table, a chair, a panel; the
// room's walls and the target are not counted). A beam is detected by a scan when the
// scan's range is within `tolerance` of the truth; a false obstacle is a beam, of any, on
// which the scan has a return nearer than the truth by more than the tolerance, or a
// return where there is nothing.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lkcalib/fusion/fuse_scan.h"
#include "lkcalib/sensor/laser_scan.h"

namespace lkcalib {

struct DetectionMetrics {
  int beams_with_obstacle = 0;   // beams whose nearest true obstacle is counted
  int detected_laser = 0;        // of them, the laser's range within tolerance
  int detected_fused = 0;        // of them, the fused range within tolerance
  int false_obstacle_beams = 0;  // fused, over every beam
  int beams = 0;                 // every beam looked at
  // |fused - truth| on each counted beam, +inf where the fused scan has no return.
  std::vector<double> fused_errors;
  // The median of fused_errors (+inf when more than half have no return); NaN when
  // there is no counted beam.
  double MedianFusedError() const;
  void Add(const DetectionMetrics& other);
};

// One scan's metrics. `truth` and `counted` have a value a beam, as `laser` and `fused`.
DetectionMetrics MeasureDetection(const std::vector<std::optional<double>>& truth,
                                  const std::vector<bool>& counted, const LaserScanRecord& laser,
                                  const FusedScan& fused, double tolerance);

}  // namespace lkcalib
