// Static poses from timed streams, shared by every importer: depth frames and laser scans
// with their times (seconds, one clock), split into poses.
//
// With depth frames, a new pose starts when consecutive frames are more than `pose_gap`
// apart; the pose takes its first frame, and its window is its frames' span grown by
// pose_gap / 2 on each side (poses are more than pose_gap apart, so windows never
// overlap); its scans are those inside the window. With laser scans only, the scans are
// split the same way, and never across two groups (two files). With `poses_at`
// (seconds from the start, the earliest time of either stream), pose k's window is
// poses_at[k] +- pose_gap / 2, its frame the one nearest poses_at[k].
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace lkcalib {

struct PoseSplitOptions {
  double pose_gap = 1.0;         // s
  std::vector<double> poses_at;  // s from the start; empty: split on gaps
};

struct SelectedPose {
  std::optional<size_t> depth;  // index into the depth times
  std::vector<size_t> scans;    // indexes into the scan times
  double time = 0.0;            // s from the start
};

// `scan_groups` is empty or one group id a scan. Throws InputError naming `where` for a
// non-positive gap, no frame and no scan, or a poses_at time with nothing near it.
std::vector<SelectedPose> SplitPoses(const std::vector<double>& depth_times,
                                     const std::vector<double>& scan_times,
                                     const std::vector<int>& scan_groups,
                                     const PoseSplitOptions& options, const std::string& where);

}  // namespace lkcalib
