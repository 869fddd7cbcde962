// One pose fused and drawn, what `lkcalib fuse` and the fusion experiment write for it:
// fused/NNN.csv (index, angle, range, source), fused/NNN.png (the top-down map) and
// overlay/NNN.png (the laser in the depth image), fusion_figures.h.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lkcalib/fusion/fuse_scan.h"
#include "lkcalib/fusion/fusion_figures.h"

namespace lkcalib {

struct FusedPoseOutputs {
  FusedScan fused;
  std::string csv;
  Picture map, overlay_picture;        // fused/NNN.png, overlay/NNN.png
  OverlayStatistics overlay;           // of overlay_picture
  int from_laser = 0, from_depth = 0;  // beams whose fused range each sensor gave
};

// index,angle,range,source: range `inf` (no obstacle in range, as pointcloud_to_laserscan
// with use_inf) and source empty where neither sensor has a return, source `laser` or
// `depth` otherwise.
std::string FormatFusedCsv(const LaserGeometry& geometry, const FusedScan& fused);

// FuseScan, then the CSV and both pictures; `truth` (the true obstacle ranges) is drawn
// on the map when given.
FusedPoseOutputs FusePose(const DepthImage& depth, const DepthIntrinsics& intrinsics,
                          const RigidTransform& depth_from_laser, const LaserGeometry& geometry,
                          const LaserScanRecord& laser, const FusionOptions& options,
                          const std::optional<DepthUnitCorrection>& unit,
                          const std::vector<std::optional<double>>* truth,
                          const std::string& title);

}  // namespace lkcalib
