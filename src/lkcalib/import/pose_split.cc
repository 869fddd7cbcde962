#include "lkcalib/import/pose_split.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "lkcalib/common/error.h"

namespace lkcalib {

namespace {

std::vector<size_t> SortedByTime(const std::vector<double>& times) {
  std::vector<size_t> order(times.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return times[a] < times[b]; });
  return order;
}

}  // namespace

std::vector<SelectedPose> SplitPoses(const std::vector<double>& depth_times,
                                     const std::vector<double>& scan_times,
                                     const std::vector<int>& scan_groups,
                                     const PoseSplitOptions& options, const std::string& where) {
  if (!(options.pose_gap > 0.0) || !std::isfinite(options.pose_gap))
    throw InputError(where + ": pose_gap: expected a positive number of seconds");
  for (double t : options.poses_at) {
    if (!std::isfinite(t)) throw InputError(where + ": poses_at: expected finite seconds");
  }
  if (depth_times.empty() && scan_times.empty())
    throw InputError(where + ": expected depth frames or laser scans, found neither");
  double start = INFINITY;
  for (double t : depth_times) start = std::min(start, t);
  for (double t : scan_times) start = std::min(start, t);
  const double half = 0.5 * options.pose_gap;
  const bool by_depth = !depth_times.empty();
  const std::vector<double>& key_times = by_depth ? depth_times : scan_times;
  const std::vector<size_t> order = SortedByTime(key_times);
  auto group = [&](size_t i) { return by_depth || scan_groups.empty() ? 0 : scan_groups[i]; };

  struct Window {
    double begin, end;
    size_t key;
    int group;
  };
  std::vector<Window> windows;
  if (options.poses_at.empty()) {
    size_t first = 0;
    for (size_t i = 1; i <= order.size(); ++i) {
      if (i == order.size() || key_times[order[i]] - key_times[order[i - 1]] > options.pose_gap ||
          group(order[i]) != group(order[i - 1])) {
        windows.push_back({key_times[order[first]] - half, key_times[order[i - 1]] + half,
                           order[first], group(order[first])});
        first = i;
      }
    }
  } else {
    for (size_t k = 0; k < options.poses_at.size(); ++k) {
      const double t = start + options.poses_at[k];
      std::optional<size_t> nearest;
      for (size_t i : order) {
        if (std::abs(key_times[i] - t) <= half &&
            (!nearest || std::abs(key_times[i] - t) < std::abs(key_times[*nearest] - t)))
          nearest = i;
      }
      if (!nearest)
        throw InputError(where + ": poses_at[" + std::to_string(k) +
                         "] = " + std::to_string(options.poses_at[k]) + " s: expected a " +
                         (by_depth ? "depth frame" : "laser scan") + " within pose_gap / 2 = " +
                         std::to_string(half) + " s; the stream spans " +
                         std::to_string(key_times[order.front()] - start) + " to " +
                         std::to_string(key_times[order.back()] - start) + " s from the start");
      windows.push_back({t - half, t + half, *nearest, group(*nearest)});
    }
  }

  std::vector<SelectedPose> poses;
  for (const Window& window : windows) {
    SelectedPose pose;
    pose.time = key_times[window.key] - start;
    if (by_depth) pose.depth = window.key;
    for (size_t i = 0; i < scan_times.size(); ++i) {
      const bool same_group = by_depth || scan_groups.empty() || scan_groups[i] == window.group;
      if (same_group && scan_times[i] >= window.begin && scan_times[i] <= window.end)
        pose.scans.push_back(i);
    }
    poses.push_back(std::move(pose));
  }
  return poses;
}

}  // namespace lkcalib
