#include "lkcalib/extraction/target_search.h"

#include <pcl/console/print.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace lkcalib {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The grid the segmentation runs on: every stride-th pixel's point, with its pixel.
struct GridCloud {
  int width = 0, height = 0;  // grid size
  // The grid cells' box that has any valid point (a Kinect's rightmost 8 columns never do):
  // the frame's edge, where a segment may continue out of view.
  int valid_min_u = 0, valid_min_v = 0, valid_max_u = -1, valid_max_v = -1;
  std::vector<Eigen::Vector3d> points;  // valid grid points
  std::vector<int> cell;                // per point, its grid cell v * width + u
  std::vector<int> point_of_cell;       // per cell, its point or -1
};

GridCloud BackProjectGrid(const DepthImage& depth, const DepthIntrinsics& k, int stride) {
  GridCloud grid;
  grid.width = (depth.width + stride - 1) / stride;
  grid.height = (depth.height + stride - 1) / stride;
  grid.point_of_cell.assign(static_cast<size_t>(grid.width) * grid.height, -1);
  const bool distorted =
      k.distortion != LensDistortion::kNone && k.width == depth.width && k.height == depth.height;
  const std::vector<Eigen::Vector2d>* rays = distorted ? &UndistortedRays(k) : nullptr;
  for (int gv = 0; gv < grid.height; ++gv) {
    for (int gu = 0; gu < grid.width; ++gu) {
      const int u = gu * stride, v = gv * stride;
      const size_t pixel = static_cast<size_t>(v) * depth.width + u;
      const std::uint16_t value = depth.values[pixel];
      if (value == 0) continue;
      if (rays && !std::isfinite((*rays)[pixel].x())) continue;
      const double z = value * k.depth_scale;
      const int cell = gv * grid.width + gu;
      grid.point_of_cell[cell] = static_cast<int>(grid.points.size());
      if (rays)
        grid.points.emplace_back(z * (*rays)[pixel].x(), z * (*rays)[pixel].y(), z);
      else
        grid.points.emplace_back(z * (u - k.cx) / k.fx, z * (v - k.cy) / k.fy, z);
      grid.cell.push_back(cell);
      if (grid.valid_max_u < 0) {
        grid.valid_min_u = grid.valid_max_u = gu;
        grid.valid_min_v = grid.valid_max_v = gv;
      }
      grid.valid_min_u = std::min(grid.valid_min_u, gu);
      grid.valid_max_u = std::max(grid.valid_max_u, gu);
      grid.valid_min_v = std::min(grid.valid_min_v, gv);
      grid.valid_max_v = std::max(grid.valid_max_v, gv);
    }
  }
  return grid;
}

// How a segment's outline meets its surroundings: from each member with a neighbour outside
// the segment, up to 3 grid steps outwards to the first valid point not in it, whose depth
// is compared with the segment's plane along that point's ray. Nearer by more than `gap`: the
// segment is seen behind it (an occluder); farther: the segment stands in front.
struct Outline {
  int occluded = 0, in_front = 0;
  bool at_frame_edge = false;  // reaches the frame's valid extent (cut by the field of view)
};

Outline MeasureOutline(const GridCloud& grid, const std::vector<int>& members, const Plane& plane,
                       const std::vector<char>& member) {
  Outline outline;
  for (int p : members) {
    const int gu = grid.cell[p] % grid.width, gv = grid.cell[p] / grid.width;
    if (gu <= grid.valid_min_u + 1 || gu >= grid.valid_max_u - 1 || gv <= grid.valid_min_v + 1 ||
        gv >= grid.valid_max_v - 1)
      outline.at_frame_edge = true;
    const int steps[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
    for (const auto& [du, dv] : steps) {
      const int nu = gu + du, nv = gv + dv;
      if (nu < 0 || nv < 0 || nu >= grid.width || nv >= grid.height) continue;
      const int first = grid.point_of_cell[nv * grid.width + nu];
      if (first >= 0 && member[first]) continue;  // inside the segment: not the outline
      for (int step = 1; step <= 3; ++step) {
        const int su = gu + step * du, sv = gv + step * dv;
        if (su < 0 || sv < 0 || su >= grid.width || sv >= grid.height) break;
        const int q = grid.point_of_cell[sv * grid.width + su];
        if (q < 0) continue;
        if (member[q]) break;
        const Eigen::Vector3d& point = grid.points[q];
        const Eigen::Vector3d ray = point / point.z();
        const double along = plane.normal.dot(ray);
        if (!(std::abs(along) > 1e-6)) break;
        const double z_plane = plane.distance / along;
        // 5 cm, or four of the depth steps a Kinect has there (z^2 / (8 b f), b f ~ 43 m px).
        const double gap = std::max(0.05, 4.0 * z_plane * z_plane / 345.0);
        if (point.z() < z_plane - gap) ++outline.occluded;
        if (point.z() > z_plane + gap || z_plane < 0) ++outline.in_front;
        break;
      }
    }
  }
  return outline;
}

// The spread of values between their 1st and 99th percentiles, scaled to the full extent of
// a uniform spread (a board's points are uniform over it; the trim drops stray pixels).
double TrimmedExtent(std::vector<double> values) {
  if (values.size() < 2) return 0.0;
  const size_t lo = values.size() / 100, hi = values.size() - 1 - values.size() / 100;
  std::nth_element(values.begin(), values.begin() + lo, values.end());
  const double low = values[lo];
  std::nth_element(values.begin(), values.begin() + hi, values.end());
  const double high = values[hi];
  const double kept = static_cast<double>(hi - lo) / (values.size() - 1);
  return (high - low) / std::max(kept, 0.5);
}

double LogRatio(double measured, double expected) {
  return measured > 0 && expected > 0 ? std::abs(std::log(measured / expected))
                                      : std::numeric_limits<double>::infinity();
}

// The measures and errors of one segment (the grid points `members`).
TargetCandidate Measure(const GridCloud& grid, const std::vector<int>& members,
                        const std::vector<char>& member, int stride, const DepthIntrinsics& k,
                        const LaserScanRecord& scan,
                        const std::vector<std::array<int, 2>>& scan_segments,
                        const std::optional<std::array<double, 2>>& target_size,
                        const TargetSearchOptions& options,
                        const LineExtractionOptions& line_options) {
  TargetCandidate c;
  c.points = static_cast<int>(members.size());
  c.plane = FitPlaneLeastSquares(grid.points, members);
  const Eigen::Vector3d& n = c.plane.plane_in_depth.normal;
  const Eigen::Vector3d sight = c.plane.centroid.normalized();
  c.view_angle_deg = std::acos(std::min(1.0, std::abs(n.dot(sight)))) * 180.0 / kPi;
  // The plane's horizontal (the camera's x turned into it) and vertical directions.
  Eigen::Vector3d horizontal = n.cross(Eigen::Vector3d::UnitY());
  if (horizontal.norm() < 1e-6) horizontal = Eigen::Vector3d::UnitX();
  horizontal.normalize();
  const Eigen::Vector3d vertical = n.cross(horizontal).normalized();
  std::vector<double> along_h, along_v;
  along_h.reserve(members.size());
  along_v.reserve(members.size());
  c.box = {std::numeric_limits<int>::max(), std::numeric_limits<int>::max(), -1, -1};
  const double pixel_area = static_cast<double>(stride) * stride / (k.fx * k.fy);
  for (int i : members) {
    const Eigen::Vector3d& p = grid.points[i];
    along_h.push_back(p.dot(horizontal));
    along_v.push_back(p.dot(vertical));
    const double range = p.norm();
    const double cos_theta = std::max(0.05, std::abs(n.dot(p)) / range);
    c.area += pixel_area * p.z() * p.z() * (p.z() / range) / cos_theta;
    const int u = (grid.cell[i] % grid.width) * stride, v = (grid.cell[i] / grid.width) * stride;
    c.box = {std::min(c.box[0], u), std::min(c.box[1], v), std::max(c.box[2], u + stride - 1),
             std::max(c.box[3], v + stride - 1)};
  }
  c.width = TrimmedExtent(along_h);
  c.height = TrimmedExtent(along_v);

  const double z = c.plane.centroid.z();
  const double baseline_focal = (k.baseline > 0 ? k.baseline : 0.075) * k.fx;
  const double disparity_sigma =
      std::sqrt(options.disparity_noise_px * options.disparity_noise_px + 1.0 / (64.0 * 12.0));
  c.expected_rms = z * z * disparity_sigma / baseline_focal;
  c.flatness_error = std::max(0.0, c.plane.rms / c.expected_rms - 1.0);

  const Outline outline = MeasureOutline(grid, members, c.plane.plane_in_depth, member);
  c.cut_by_frame = outline.at_frame_edge;
  const int sides = outline.occluded + outline.in_front;
  c.occluded_share = sides > 0 ? static_cast<double>(outline.occluded) / sides : 0.0;
  c.outline_samples = sides;
  if (target_size) {
    // A segment the frame's edge cuts may be smaller than the target, down to half of it
    // in each extent (a quarter of its area), never larger.
    const auto error = [&c](double measured, double expected, double least) {
      if (!c.cut_by_frame || measured >= expected) return LogRatio(measured, expected);
      return measured >= least * expected ? 0.0 : LogRatio(measured, least * expected);
    };
    const double w = (*target_size)[0], h = (*target_size)[1];
    const double upright = std::max(error(c.width, w, 0.5), error(c.height, h, 0.5));
    const double turned = std::max(error(c.width, h, 0.5), error(c.height, w, 0.5));
    c.size_error = std::min(upright, turned);
    c.area_error = error(c.area, w * h, 0.25);
  }
  // A capture without a laser (a depth camera against a colour camera): the segment is
  // scored on the depth data alone.
  const bool laser = !scan.ranges.empty();
  if (laser) c.beams = NearestScanSegment(scan, scan_segments, c.plane.centroid, line_options);
  if (!laser) {
    c.laser_error = 0.0;
  } else if (c.beams) {
    const std::vector<std::pair<int, Eigen::Vector2d>> points = ScanPoints(scan);
    const Eigen::Vector2d* first = nullptr;
    const Eigen::Vector2d* last = nullptr;
    for (const auto& [beam, point] : points) {
      if (beam < (*c.beams)[0] || beam > (*c.beams)[1]) continue;
      if (first == nullptr) first = &point;
      last = &point;
    }
    if (first != nullptr) c.laser_length = (*last - *first).norm();
    c.laser_error = LogRatio(c.laser_length, c.width);
  } else {
    c.laser_error = std::numeric_limits<double>::infinity();
  }
  // A board is a rectangle: its area fills the box of its extents (a corner of a ceiling or
  // a wall between furniture does not).
  c.fill = c.width > 0 && c.height > 0 ? c.area / (c.width * c.height) : 0.0;
  const double fill_error = c.fill >= 1.0 ? 0.0 : std::log(1.0 / std::max(c.fill, 1e-6));
  c.score = c.size_error + c.area_error + c.flatness_error + c.view_angle_deg / 90.0 +
            std::min(c.laser_error, 10.0) + fill_error;

  std::ostringstream why;
  why << std::fixed << std::setprecision(2);
  if (c.view_angle_deg > options.max_view_angle_deg) {
    why << "seen at " << std::setprecision(0) << c.view_angle_deg << " deg (a floor or side wall)";
  } else if (c.fill < options.min_fill) {
    why << "its area fills " << std::setprecision(0) << 100 * c.fill
        << " % of its extents (not a rectangle)";
  } else if (c.outline_samples >= options.min_outline_samples &&
             c.occluded_share > options.max_occluded_share) {
    why << "seen behind nearer things along " << std::setprecision(0) << 100 * c.occluded_share
        << " % of its outline (background, not a board held in front)";
  } else if (target_size && c.size_error > std::log(options.size_tolerance)) {
    why << "its " << c.width << " x " << c.height << " m is not the target's " << (*target_size)[0]
        << " x " << (*target_size)[1] << " m";
  } else if (target_size && c.area_error > std::log(options.area_tolerance)) {
    why << "its area " << c.area << " m^2 is not the target's "
        << (*target_size)[0] * (*target_size)[1] << " m^2";
  } else if (c.plane.rms > options.flatness_tolerance * c.expected_rms) {
    why << "not flat: rms " << std::setprecision(1) << 1000 * c.plane.rms << " mm, expected "
        << 1000 * c.expected_rms << " mm";
  } else if (laser && !c.beams) {
    why << "no laser segment near it";
  } else if (laser && c.laser_error > std::log(options.laser_tolerance)) {
    why << "the laser crosses it along " << c.laser_length << " m, its width is " << c.width
        << " m";
  } else {
    c.convincing = true;
    why << "target";
  }
  c.verdict = why.str();
  return c;
}

void SortCandidates(std::vector<TargetCandidate>* candidates) {
  std::stable_sort(candidates->begin(), candidates->end(),
                   [](const TargetCandidate& a, const TargetCandidate& b) {
                     if (a.convincing != b.convincing) return a.convincing;
                     return a.score < b.score;
                   });
}

}  // namespace

bool TargetSearchOptions::Check(std::string* error) const {
  if (stride < 1 || max_planes < 1 || !(plane_threshold > 0) || min_segment_points < 3 ||
      !(size_tolerance > 1) || !(area_tolerance > 1) || !(laser_tolerance > 1) ||
      !(flatness_tolerance > 1) || !(disparity_noise_px > 0) ||
      !(max_occluded_share > 0 && max_occluded_share <= 1) || min_outline_samples < 1 ||
      !(min_fill >= 0 && min_fill < 1) || !(max_view_angle_deg > 0 && max_view_angle_deg < 90)) {
    *error =
        "target search: expected stride >= 1, planes >= 1, a threshold > 0, tolerances > 1, a "
        "view angle in (0, 90) deg";
    return false;
  }
  return true;
}

std::vector<TargetCandidate> FindTargetCandidates(
    const DepthImage& depth, const DepthIntrinsics& intrinsics, const LaserScanRecord& scan,
    const std::optional<std::array<double, 2>>& target_size, const TargetSearchOptions& options,
    const LineExtractionOptions& line_options) {
  // PCL's RANSAC reports every degenerate sample on stderr; in a whole image's cloud (walls
  // a single depth step thick) they are many, and expected.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  const GridCloud grid = BackProjectGrid(depth, intrinsics, options.stride);
  const std::vector<std::array<int, 2>> scan_segments = SplitScanSegments(scan, line_options);
  PlaneExtractionOptions ransac;
  ransac.distance_threshold = options.plane_threshold;
  ransac.min_inliers = options.min_segment_points;
  std::vector<int> remaining(grid.points.size());
  for (size_t i = 0; i < remaining.size(); ++i) remaining[i] = static_cast<int>(i);
  std::vector<char> inlier(grid.points.size(), 0);   // this round's plane, by point
  std::vector<char> taken(grid.points.size(), 0);    // in a segment already
  std::vector<char> member(grid.points.size(), 0);   // in the segment being measured
  std::vector<int> visited(grid.points.size(), -1);  // the last flood fill that saw it
  int fill = 0;
  // Grid neighbours on one surface: at most 3 depth steps (z^2 / (8 b f) each), a surface
  // at 75 deg's spread over a grid step (z stride tan 75 deg / f = 3.7 z stride / f) and
  // 1 cm apart in depth.
  const double baseline_focal =
      (intrinsics.baseline > 0 ? intrinsics.baseline : 0.075) * intrinsics.fx;
  const double step_factor = 3.0 / (8.0 * baseline_focal);
  const double slope_factor = 3.7 * options.stride / intrinsics.fx;
  std::vector<TargetCandidate> candidates;
  std::vector<int> stack, members;
  // The points connected to `seeds` on the grid (4-neighbours) that `accept`s, not taken.
  const auto flood = [&](const std::vector<int>& seeds, const auto& accept) {
    ++fill;
    members.clear();
    stack.clear();
    for (int seed : seeds) {
      if (visited[seed] == fill || taken[seed] || !accept(seed)) continue;
      visited[seed] = fill;
      stack.push_back(seed);
    }
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      members.push_back(p);
      const int gu = grid.cell[p] % grid.width, gv = grid.cell[p] / grid.width;
      const int neighbours[4][2] = {{gu - 1, gv}, {gu + 1, gv}, {gu, gv - 1}, {gu, gv + 1}};
      for (const auto& [nu, nv] : neighbours) {
        if (nu < 0 || nv < 0 || nu >= grid.width || nv >= grid.height) continue;
        const int q = grid.point_of_cell[nv * grid.width + nu];
        if (q < 0 || visited[q] == fill || taken[q] || !accept(q)) continue;
        // Not across an occlusion: neighbours on one surface are a few depth steps apart.
        const double zp = grid.points[p].z(), zq = grid.points[q].z();
        if (std::abs(zp - zq) > 0.01 + zp * (slope_factor + zp * step_factor)) continue;
        visited[q] = fill;
        stack.push_back(q);
      }
    }
    std::sort(members.begin(), members.end());
  };
  for (int round = 0; round < options.max_planes &&
                      static_cast<int>(remaining.size()) >= options.min_segment_points;
       ++round) {
    std::vector<Eigen::Vector3d> subset;
    subset.reserve(remaining.size());
    for (int i : remaining) subset.push_back(grid.points[i]);
    std::vector<int> found;
    if (!FitPlaneRansac(subset, ransac, &found)) break;
    for (int i : found) inlier[remaining[i]] = 1;
    // Each connected component of the plane's inliers grown into its own surface: its
    // least-squares plane refitted and the connected points within the threshold of it
    // taken, twice (a RANSAC hypothesis of three points is often a tilted cut through a
    // surface, which would leave the rest of it to later rounds in pieces).
    for (int i : found) {
      const int seed = remaining[i];
      if (taken[seed] || !inlier[seed]) continue;
      flood({seed}, [&](int q) { return inlier[q] != 0; });
      if (static_cast<int>(members.size()) < options.min_segment_points) {
        for (int q : members) inlier[q] = 0;  // a fragment: it leaves with the round's inliers
        continue;
      }
      for (int pass = 0; pass < 2; ++pass) {
        const PlaneFit fit = FitPlaneLeastSquares(grid.points, members);
        const Plane plane = fit.plane_in_depth;
        std::vector<int> seeds;
        seeds.swap(members);  // flood fills members anew
        flood(seeds, [&](int q) {
          return std::abs(plane.normal.dot(grid.points[q]) - plane.distance) <=
                 options.plane_threshold;
        });
        if (static_cast<int>(members.size()) < options.min_segment_points) break;
      }
      for (int q : members) inlier[q] = 0;
      if (static_cast<int>(members.size()) < options.min_segment_points) continue;
      for (int q : members) taken[q] = 1;
      for (int q : members) member[q] = 1;
      candidates.push_back(Measure(grid, members, member, options.stride, intrinsics, scan,
                                   scan_segments, target_size, options, line_options));
      for (int q : members) member[q] = 0;
    }
    // This round's inliers leave with what the segments took (their plane was found: the
    // fragments too small to be a segment are not the target's).
    std::vector<int> next;
    next.reserve(remaining.size());
    for (size_t i = 0; i < remaining.size(); ++i) {
      if (!taken[remaining[i]]) next.push_back(remaining[i]);
    }
    for (int i : found) taken[remaining[i]] = 1;
    next.erase(std::remove_if(next.begin(), next.end(), [&](int q) { return taken[q] != 0; }),
               next.end());
    remaining.swap(next);
  }
  SortCandidates(&candidates);
  return candidates;
}

void MarkStaticCandidates(std::vector<std::vector<TargetCandidate>>* candidates) {
  const int poses = static_cast<int>(candidates->size());
  if (poses < 4) return;
  const double max_angle = std::cos(3.0 * kPi / 180.0);
  const auto same = [max_angle](const TargetCandidate& a, const TargetCandidate& b) {
    const Plane& p = a.plane.plane_in_depth;
    const Plane& q = b.plane.plane_in_depth;
    return p.normal.dot(q.normal) >= max_angle && std::abs(p.distance - q.distance) <= 0.03 &&
           (a.plane.centroid - b.plane.centroid).norm() <= 0.25;
  };
  const int needed = std::max(2, poses / 2);  // half of the poses - 1 others, rounded up
  for (int j = 0; j < poses; ++j) {
    for (TargetCandidate& c : (*candidates)[j]) {
      c.recurrences = 0;
      for (int k = 0; k < poses; ++k) {
        if (k == j) continue;
        const std::vector<TargetCandidate>& others = (*candidates)[k];
        if (std::any_of(others.begin(), others.end(),
                        [&](const TargetCandidate& o) { return same(c, o); }))
          ++c.recurrences;
      }
      if (c.recurrences >= needed) {
        c.static_scenery = true;
        if (c.convincing) {
          c.convincing = false;
          c.verdict = "static: the same plane in " + std::to_string(c.recurrences) + " of the " +
                      std::to_string(poses - 1) + " other poses (scenery, not the target)";
        }
      }
    }
  }
  for (std::vector<TargetCandidate>& list : *candidates) SortCandidates(&list);
}

int ChosenCandidate(const std::vector<TargetCandidate>& candidates) {
  return !candidates.empty() && candidates.front().convincing ? 0 : -1;
}

std::string DescribeCandidate(const TargetCandidate& c) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << "plane d " << c.plane.plane_in_depth.distance
      << " m, " << c.width << " x " << c.height << " m, " << c.area << " m^2, "
      << std::setprecision(0) << c.view_angle_deg << " deg, rms " << std::setprecision(1)
      << 1000 * c.plane.rms << " mm, fill " << std::setprecision(2) << c.fill << ", hidden "
      << std::setprecision(0) << 100 * c.occluded_share << " %" << (c.cut_by_frame ? ", cut" : "");
  if (c.beams) {
    out << std::setprecision(2) << ", laser " << c.laser_length << " m (beams " << (*c.beams)[0]
        << "-" << (*c.beams)[1] << ")";
  }
  out << std::setprecision(2) << ", score " << c.score << ": " << c.verdict;
  return out.str();
}

}  // namespace lkcalib
