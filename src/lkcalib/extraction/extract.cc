#include "lkcalib/extraction/extract.h"

#include <cmath>

namespace lkcalib {

bool ExtractionOptions::Check(std::string* error) const {
  if (depth_correction && !(depth_correction_baseline_focal > 0 && depth_correction->scale > 0 &&
                            std::isfinite(depth_correction->disparity_offset_px))) {
    *error = "depth correction: expected a positive scale and b fx and a finite offset";
    return false;
  }
  if (depth_unit && !depth_unit->Check(error)) return false;
  if (depth_unit && depth_correction) {
    *error =
        "a depth unit and a depth correction: expected one (write rt-depth's result as a "
        "depth unit, or correct the nominal unit)";
    return false;
  }
  if (target_size && !((*target_size)[0] > 0 && (*target_size)[1] > 0)) {
    *error = "target size: expected a positive width and height, m";
    return false;
  }
  return plane.Check(error) && line.Check(error) && search.Check(error);
}

PoseExtraction ExtractPose(int id, const DepthImage& depth, const DepthIntrinsics& intrinsics,
                           const std::optional<RegionOfInterest>& roi, const LaserScanRecord& scan,
                           const std::optional<std::array<int, 2>>& beams,
                           const ExtractionOptions& options, const TargetCandidate* found) {
  PoseExtraction extraction;
  extraction.id = id;
  std::optional<RegionOfInterest> region = roi;
  if (found) {
    // The candidate's box, a grid step wider each side; its points near its plane below.
    const int grow = options.search.stride;
    region = RegionOfInterest();
    region->box = std::array<int, 4>{found->box[0] - grow, found->box[1] - grow,
                                     found->box[2] + grow, found->box[3] + grow};
    extraction.found_box = region->box;
  }
  extraction.cloud = BackProject(depth, intrinsics, region);
  if (found) {
    const Plane& plane = found->plane.plane_in_depth;
    const double gate = 2 * options.search.plane_threshold;
    size_t kept = 0;
    for (const Eigen::Vector3d& point : extraction.cloud) {
      if (std::abs(plane.normal.dot(point) - plane.distance) <= gate)
        extraction.cloud[kept++] = point;
    }
    extraction.cloud.resize(kept);
  }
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
  if (scan.ranges.empty()) {  // no laser: the plane alone, with its covariance
    extraction.ok = true;
    extraction.observation.id = id;
    extraction.observation.plane_in_camera = plane->plane_in_depth;
    extraction.observation.plane_covariance =
        PlaneFitCovariance(extraction.cloud, extraction.plane_inliers);
    return extraction;
  }
  const std::optional<std::array<int, 2>> line_beams = beams || !found ? beams : found->beams;
  const std::optional<LineFit> line =
      FitTargetLine(scan, line_beams, plane->centroid, options.line, &extraction.problem);
  if (!line) return extraction;
  extraction.line = *line;
  extraction.ok = true;
  extraction.observation.id = id;
  extraction.observation.plane_in_camera = plane->plane_in_depth;
  extraction.observation.points_in_laser = line->points;
  return extraction;
}

}  // namespace lkcalib

namespace lkcalib {

PoseExtraction SearchAndExtractPose(int id, const DepthImage& depth,
                                    const DepthIntrinsics& intrinsics, const LaserScanRecord& scan,
                                    const std::optional<std::array<int, 2>>& beams,
                                    const ExtractionOptions& options,
                                    std::vector<TargetCandidate> candidates) {
  const int chosen = ChosenCandidate(candidates);
  PoseExtraction extraction;
  if (chosen >= 0) {
    extraction =
        ExtractPose(id, depth, intrinsics, std::nullopt, scan, beams, options, &candidates[chosen]);
  } else {
    extraction.id = id;
    extraction.problem = candidates.empty() ? "no planar segment in the image"
                                            : "no convincing target: the best segment is " +
                                                  DescribeCandidate(candidates.front());
  }
  extraction.searched = true;
  extraction.candidates = std::move(candidates);
  return extraction;
}

}  // namespace lkcalib
