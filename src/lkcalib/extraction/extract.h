// One pose's decoded frames to a plane-line correspondence (the paper's Section 2.2): the
// RANSAC plane of the depth ROI and the laser points of the target segment projected
// onto their fitted line — the input of Eq. (4). Frames come decoded (io reads files,
// the simulator renders in memory): extraction opens nothing.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "lkcalib/correspondences/pose_observation.h"
#include "lkcalib/extraction/depth_plane.h"
#include "lkcalib/extraction/laser_line.h"
#include "lkcalib/geometry/depth_correction.h"
#include "lkcalib/sensor/depth_image.h"
#include "lkcalib/sensor/laser_scan.h"

namespace lkcalib {

// Every extraction option, under the one set of names the configs (`extraction:`) and
// the CLI (`--plane-threshold` ...) use: plane_threshold, ransac_iterations,
// laser_line_threshold, project_onto_line, use_ground_truth_beams.
struct ExtractionOptions {
  PlaneExtractionOptions plane;
  LineExtractionOptions line;
  bool use_ground_truth_beams = false;  // simulated data: the true beam interval
  // A depth unit's error found by rt-depth (`extract --depth-correction`), applied to every
  // back-projected point before the plane fit (geometry/depth_correction.h, CorrectPoint),
  // with the b fx it was estimated against.
  std::optional<DepthCorrection> depth_correction;
  double depth_correction_baseline_focal = 0.0;
  bool Check(std::string* error) const;
};

struct PoseExtraction {
  int id = 0;
  bool ok = false;
  std::string problem;                 // why the pose gave no correspondence
  std::vector<Eigen::Vector3d> cloud;  // the ROI back-projected, depth frame, metres
  std::vector<int> plane_inliers;      // indices into cloud of the plane's RANSAC inliers
  PlaneFit plane;
  LineFit line;
  PoseObservation observation;  // meaningful when ok
};

// `beams`, when given, is the target's beam interval (the user's, or the ground truth's);
// otherwise it is searched for by line RANSAC near the depth plane's centroid.
PoseExtraction ExtractPose(int id, const DepthImage& depth, const DepthIntrinsics& intrinsics,
                           const std::optional<RegionOfInterest>& roi, const LaserScanRecord& scan,
                           const std::optional<std::array<int, 2>>& beams,
                           const ExtractionOptions& options);

}  // namespace lkcalib
