#include "lkcalib/extraction/extract.h"

namespace lkcalib {

ExtractionResult ExtractCorrespondences(const Dataset& dataset, const ExtractionOptions& options) {
  ExtractionResult result;
  result.correspondences.frame_plane = "depth";
  for (const DatasetPose& pose : dataset.poses) {
    PoseExtraction extraction;
    extraction.id = pose.id;
    const DepthImage depth = ReadDepthPng(dataset.Path(pose.depth), dataset.depth_camera);
    const std::vector<Eigen::Vector3d> cloud = BackProject(depth, dataset.depth_camera, pose.roi);
    const std::optional<PlaneFit> plane = FitTargetPlane(cloud, options.plane);
    if (!plane) {
      extraction.problem = "no plane with enough inliers in the region";
      result.poses.push_back(extraction);
      continue;
    }
    extraction.plane = *plane;
    const LaserScanRecord scan = ReadLaserCsv(dataset.Path(pose.laser), dataset.laser);
    std::optional<std::array<int, 2>> beams = pose.laser_beams;
    if (!beams && options.use_ground_truth_beams && pose.ground_truth)
      beams = pose.ground_truth->laser_beams;
    if (!beams) beams = FindTargetBeams(scan, plane->centroid, options.line);
    if (!beams) {
      extraction.problem = "no laser segment matches the target";
      result.poses.push_back(extraction);
      continue;
    }
    const std::optional<LineFit> line = FitLine(scan, *beams, options.line);
    if (!line) {
      extraction.problem = "too few laser points on the target";
      result.poses.push_back(extraction);
      continue;
    }
    extraction.line = *line;
    extraction.ok = true;
    PoseObservation observation;
    observation.id = pose.id;
    observation.plane_in_depth = plane->plane_in_depth;
    observation.points_in_laser = line->points;
    result.correspondences.poses.push_back(observation);
    result.poses.push_back(extraction);
  }
  return result;
}

}  // namespace lkcalib
