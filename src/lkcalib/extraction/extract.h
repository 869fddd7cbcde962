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
#include "lkcalib/extraction/target_search.h"
#include "lkcalib/geometry/depth_correction.h"
#include "lkcalib/sensor/depth_image.h"
#include "lkcalib/sensor/depth_unit.h"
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
  // A pose without an ROI: the target searched for in the whole image (target_search.h),
  // scored against this size (width, height, m) when known.
  TargetSearchOptions search;
  std::optional<std::array<double, 2>> target_size;
  // `extract --depth-unit`: the depth unit (sensor/depth_unit.h) every pose's raw disparity
  // is converted with instead of its stored depth (a dataset with raw files).
  std::optional<DepthUnit> depth_unit;
  // `extract --planes-only`: the dataset's laser left out, every pose's plane alone with its
  // covariance (what `lkcalib rig` calibrates camera_from_depth and the depth unit from).
  bool planes_only = false;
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
  // A pose without an ROI: the search's candidates, best first (the first is the target
  // when it is convincing), and the box of the one extracted.
  bool searched = false;
  std::vector<TargetCandidate> candidates;
  std::optional<std::array<int, 4>> found_box;
};

// A scan without beams (a capture without a laser) gives the plane alone: ok with no laser
// points, a planes-only correspondence, the plane's covariance from its inliers with it
// (PlaneFitCovariance: the plane pairs of `lkcalib rig` weigh each pose by it; with a laser,
// rt's covariance counts the depth planes' error from the pairs instead, calib/rig.h). `beams`,
// when given, is the target's beam interval (the user's, or the ground truth's); otherwise it is
// searched for by line RANSAC near the depth plane's centroid. `found`, a candidate of the target
// search, stands for the ROI: the points of its box near its plane, its laser segment unless
// `beams` are given.
PoseExtraction ExtractPose(int id, const DepthImage& depth, const DepthIntrinsics& intrinsics,
                           const std::optional<RegionOfInterest>& roi, const LaserScanRecord& scan,
                           const std::optional<std::array<int, 2>>& beams,
                           const ExtractionOptions& options,
                           const TargetCandidate* found = nullptr);

// A pose without an ROI: extracted from the candidate chosen among `candidates`, the pose's
// FindTargetCandidates (marked across the capture by MarkStaticCandidates). No convincing
// candidate: not ok, the problem naming the best one and why it is not the target.
PoseExtraction SearchAndExtractPose(int id, const DepthImage& depth,
                                    const DepthIntrinsics& intrinsics, const LaserScanRecord& scan,
                                    const std::optional<std::array<int, 2>>& beams,
                                    const ExtractionOptions& options,
                                    std::vector<TargetCandidate> candidates);

}  // namespace lkcalib
