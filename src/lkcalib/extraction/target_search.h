// The target found in a whole depth image, without a user's ROI (the paper's Section 5
// names this automatic detection as its future work). The depth cloud, on a grid of every
// `stride`-th pixel, is cut into planar segments by sequential RANSAC planes (PCL's, as
// extraction/depth_plane.h) each split into the connected components of its inliers on the
// pixel grid. Each segment is scored against what a target is:
//   size     its extents along the plane's horizontal and vertical directions and its
//            area (each pixel's footprint z^2 cos(alpha) / (fx fy cos(theta)), alpha the
//            ray's angle off the optical axis, theta its angle to the plane's normal)
//            against the target's width and height (either way up);
//   facing   the angle between its normal and the line of sight to its centroid;
//   flatness its rms about its plane against the depth noise expected at its range
//            (sigma_z = z^2 sigma_d / (b f), with the 1/8 px disparity step's z^2 / (8 b f)
//            / sqrt(12));
//   laser    a straight laser segment near its bearing and range (FindTargetBeams) whose
//            length fits its horizontal extent: the scan plane cuts a board along its width
//            (not scored when the scan is empty: a capture without a laser);
//   fill     a board is a rectangle: its area fills the box of its extents;
//   outline  a board is held in front of what is behind it: a segment that nearer things
//            hide along most of its outline is background; one the frame's edge cuts may
//            be smaller than the target (its size is then only an upper bound);
//   motion   across the poses of a capture the target moves: a segment whose plane and
//            centroid recur in half of the other poses is scenery (MarkStaticCandidates).
// A candidate is convincing when every measure is within its tolerance; the best
// convincing one (the smallest sum of the log-ratio errors) is the target.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "lkcalib/extraction/depth_plane.h"
#include "lkcalib/extraction/laser_line.h"
#include "lkcalib/sensor/depth_image.h"
#include "lkcalib/sensor/laser_scan.h"

namespace lkcalib {

struct TargetSearchOptions {
  int stride = 2;                 // segmentation grid step, pixels
  int max_planes = 12;            // sequential RANSAC planes
  double plane_threshold = 0.03;  // m; wider than a 4 m Kinect depth step (3.5 cm at 3.5 m)
  int min_segment_points = 120;   // on the grid
  double max_view_angle_deg = 70.0;
  double size_tolerance = 1.35;      // largest ratio of an extent to the target's (either way)
  double area_tolerance = 1.6;       // largest ratio of the area to width x height (either way)
  double laser_tolerance = 1.5;      // largest ratio of the laser chord to the horizontal extent
  double flatness_tolerance = 3.0;   // largest rms over the expected depth noise
  double disparity_noise_px = 0.06;  // the depth noise's disparity sigma (Kinect: 0.06 px)
  // A segment seen behind nearer things along more than this share of its outline is
  // background (a wall between furniture), when at least `min_outline_samples` outline
  // points were compared.
  double max_occluded_share = 0.5;
  double min_fill = 0.6;  // least share of its extents' box its area fills
  int min_outline_samples = 12;
  bool Check(std::string* error) const;
};

struct TargetCandidate {
  PlaneFit plane;                // of the segment's grid points
  std::array<int, 4> box{};      // its pixels' box, full image, inclusive
  int points = 0;                // on the grid
  double width = 0, height = 0;  // extents along the plane's horizontal and vertical, m
  double area = 0;               // m^2
  double view_angle_deg = 0;
  double expected_rms = 0;                  // the depth noise at its centroid's range, m
  std::optional<std::array<int, 2>> beams;  // the laser segment that agrees with it
  double laser_length = 0;                  // m, that segment's chord
  // The errors: |log(measured / expected)| (size: the worse extent; flatness: the excess
  // over 1 of rms / expected, 0 when below).
  double size_error = 0, area_error = 0, laser_error = 0, flatness_error = 0;
  // The outline: cut by the frame's edge (then a smaller size than the target's is no error),
  // and the share of its compared outline points where something nearer hides it.
  bool cut_by_frame = false;
  double fill = 0;  // area / (width x height)
  double occluded_share = 0;
  int outline_samples = 0;
  bool static_scenery = false;  // MarkStaticCandidates: recurs across the poses
  int recurrences = 0;          // in how many other poses
  double score = 0;             // the sum of the errors and the view angle / 90 deg
  bool convincing = false;
  std::string verdict;  // why not convincing, or "target"
};

// Every planar segment of the image with its measures and scores, best first. `target_size`
// (width, height, m) empty: size and area are not scored (and not required).
std::vector<TargetCandidate> FindTargetCandidates(
    const DepthImage& depth, const DepthIntrinsics& intrinsics, const LaserScanRecord& scan,
    const std::optional<std::array<double, 2>>& target_size, const TargetSearchOptions& options,
    const LineExtractionOptions& line_options);

// Across a capture's poses (candidates[j] of pose j): a candidate whose plane (normal within
// 3 deg, distance within 3 cm) and centroid (within 0.25 m) recur among the candidates of at
// least half the other poses (and 2) is marked static scenery and stops being convincing;
// each pose's list is re-sorted. No effect with fewer than 4 poses.
void MarkStaticCandidates(std::vector<std::vector<TargetCandidate>>* candidates);

// The best convincing candidate's index, -1 when there is none (the list is sorted: 0 or -1).
int ChosenCandidate(const std::vector<TargetCandidate>& candidates);

// "plane d 2.41 m, 0.79 x 0.80 m, 0.63 m^2, 12 deg, laser 0.78 m, score 0.21" and the verdict.
std::string DescribeCandidate(const TargetCandidate& candidate);

}  // namespace lkcalib
