#include "lkcalib/extraction/extract.h"

#include <cmath>

namespace lkcalib {

bool ExtractionOptions::Check(std::string* error) const {
  if (depth_correction && !(depth_correction_baseline_focal > 0 && depth_correction->scale > 0 &&
                            std::isfinite(depth_correction->disparity_offset_px))) {
    *error = "depth correction: expected a positive scale and b fx and a finite offset";
    return false;
  }
  return plane.Check(error) && line.Check(error);
}

PoseExtraction ExtractPose(int id, const DepthImage& depth, const DepthIntrinsics& intrinsics,
                           const std::optional<RegionOfInterest>& roi, const LaserScanRecord& scan,
                           const std::optional<std::array<int, 2>>& beams,
                           const ExtractionOptions& options) {
  PoseExtraction extraction;
  extraction.id = id;
  extraction.cloud = BackProject(depth, intrinsics, roi);
  if (options.depth_correction) {
    size_t kept = 0;
    for (const Eigen::Vector3d& point : extraction.cloud) {
      Eigen::Vector3d corrected;
      if (CorrectPoint(point, *options.depth_correction, options.depth_correction_baseline_focal,
                       &corrected)) {
        extraction.cloud[kept++] = corrected;
      }
    }
    extraction.cloud.resize(kept);
  }
  const std::optional<PlaneFit> plane =
      FitTargetPlane(extraction.cloud, options.plane, &extraction.plane_inliers);
  if (!plane) {
    extraction.problem = "no plane with enough inliers in the region";
    return extraction;
  }
  extraction.plane = *plane;
  const std::optional<LineFit> line =
      FitTargetLine(scan, beams, plane->centroid, options.line, &extraction.problem);
  if (!line) return extraction;
  extraction.line = *line;
  extraction.ok = true;
  extraction.observation.id = id;
  extraction.observation.plane_in_camera = plane->plane_in_depth;
  extraction.observation.points_in_laser = line->points;
  return extraction;
}

}  // namespace lkcalib
