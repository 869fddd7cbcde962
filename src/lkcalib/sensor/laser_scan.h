// A decoded 2-D laser scan and the geometry of its beams (angles, range limits): what io
// decodes from a dataset and the simulator renders, and what extraction reads.
#pragma once

#include <optional>
#include <vector>

namespace lkcalib {

struct LaserGeometry {
  double angle_min = -2.0862;
  double angle_increment = 0.0061359;
  int beams = 682;
  double range_min = 0.02, range_max = 5.6;
};

// One scan: per beam its angle (rad), range (m) and intensity, empty when invalid.
struct LaserScanRecord {
  std::vector<double> angles;
  std::vector<std::optional<double>> ranges;
  std::vector<std::optional<double>> intensities;
};

// A static pose's every scan with its time (s from the recording's start).
struct LaserScanSeries {
  std::vector<double> times;
  std::vector<LaserScanRecord> scans;
};

// The per-beam median of the valid ranges of `scans` (same beam count; empty where no
// scan has a valid range) with no intensities: a static pose's repeated scans as one.
LaserScanRecord MedianScan(const std::vector<LaserScanRecord>& scans);

}  // namespace lkcalib
