#include "lkcalib/fusion/fused_pose.h"

#include <sstream>

#include "lkcalib/common/format.h"

namespace lkcalib {

std::string FormatFusedCsv(const LaserGeometry& geometry, const FusedScan& fused) {
  std::ostringstream csv;
  csv << "index,angle,range,source\n";
  for (int i = 0; i < geometry.beams; ++i) {
    const double angle = geometry.angle_min + i * geometry.angle_increment;
    csv << i << "," << RoundTrip(angle) << ",";
    // No return from either sensor: +inf, no obstacle in range (pointcloud_to_laserscan's
    // use_inf).
    csv << (fused.source[i] != RangeSource::kNone ? RoundTrip(fused.ranges[i]) : "inf");
    csv << ","
        << (fused.source[i] == RangeSource::kLaser   ? "laser"
            : fused.source[i] == RangeSource::kDepth ? "depth"
                                                     : "")
        << "\n";
  }
  return csv.str();
}

FusedPoseOutputs FusePose(const DepthImage& depth, const DepthIntrinsics& intrinsics,
                          const RigidTransform& depth_from_laser, const LaserGeometry& geometry,
                          const LaserScanRecord& laser, const FusionOptions& options,
                          const std::optional<DepthUnitCorrection>& unit,
                          const std::vector<std::optional<double>>* truth,
                          const std::string& title) {
  FusedPoseOutputs out;
  out.fused = FuseScan(depth, intrinsics, depth_from_laser, geometry, laser, options, unit);
  out.csv = FormatFusedCsv(geometry, out.fused);
  for (RangeSource source : out.fused.source) {
    out.from_laser += source == RangeSource::kLaser;
    out.from_depth += source == RangeSource::kDepth;
  }
  out.map = TopDownMap(geometry, laser, out.fused, truth, title);
  out.overlay_picture =
      LaserOverlay(depth, intrinsics, depth_from_laser, geometry, laser, unit, title, &out.overlay);
  return out;
}

}  // namespace lkcalib
