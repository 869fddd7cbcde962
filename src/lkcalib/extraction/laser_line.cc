#include "lkcalib/extraction/laser_line.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "lkcalib/common/random.h"

namespace lkcalib {

bool LineExtractionOptions::Check(std::string* error) const {
  if (!(ransac_threshold > 0) || ransac_iterations <= 0 || min_points < 2 || max_gap_beams < 0 ||
      !(min_length >= 0) || trim_beams < 0) {
    *error = "expected laser_line_threshold > 0 and positive line parameters";
    return false;
  }
  return true;
}

std::vector<std::pair<int, Eigen::Vector2d>> ScanPoints(const LaserScanRecord& scan) {
  std::vector<std::pair<int, Eigen::Vector2d>> points;
  for (size_t i = 0; i < scan.angles.size(); ++i) {
    if (!scan.ranges[i] || *scan.ranges[i] <= 0.0) continue;
    points.emplace_back(
        static_cast<int>(i),
        *scan.ranges[i] * Eigen::Vector2d(std::cos(scan.angles[i]), std::sin(scan.angles[i])));
  }
  return points;
}

std::optional<LineFit> FitLine(const LaserScanRecord& scan, std::array<int, 2> beams,
                               const LineExtractionOptions& options) {
  LineFit fit;
  fit.beams = {beams[0] + options.trim_beams, beams[1] - options.trim_beams};
  for (const auto& [beam, point] : ScanPoints(scan)) {
    if (beam >= fit.beams[0] && beam <= fit.beams[1]) fit.raw_points.push_back(point);
  }
  if (static_cast<int>(fit.raw_points.size()) < options.min_points) return std::nullopt;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : fit.raw_points) centroid += p;
  centroid /= static_cast<double>(fit.raw_points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& p : fit.raw_points)
    scatter += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
  fit.point = centroid;
  fit.direction = solver.eigenvectors().col(1).normalized();
  if (fit.direction.y() < 0) fit.direction = -fit.direction;  // a fixed orientation
  const Eigen::Vector2d normal(-fit.direction.y(), fit.direction.x());
  double squares = 0.0;
  for (const Eigen::Vector2d& p : fit.raw_points) {
    const double along = (p - centroid).dot(fit.direction);
    squares += std::pow((p - centroid).dot(normal), 2);
    fit.points.push_back(
        options.project_onto_line ? Eigen::Vector2d(centroid + along * fit.direction) : p);
  }
  fit.rms = std::sqrt(squares / fit.raw_points.size());
  return fit;
}

namespace {

// How far a laser segment's centroid is from the target's (its range and bearing in a
// forward-looking laser: depth z forward, x right; laser x forward, y left), in metres
// (range difference + range x bearing difference); infinite outside the gates.
struct TargetDirection {
  double range, bearing;
  explicit TargetDirection(const Eigen::Vector3d& centroid_in_camera)
      : range(centroid_in_camera.norm()),
        bearing(std::atan2(-centroid_in_camera.x(), centroid_in_camera.z())) {}
  double Score(const Eigen::Vector2d& centroid, const LineExtractionOptions& options) const {
    const double r = centroid.norm();
    const double b = std::atan2(centroid.y(), centroid.x());
    const bool near =
        std::abs(b - bearing) <= options.max_bearing_error_deg * 3.14159265358979323846 / 180.0 &&
        std::abs(r - range) <= options.max_range_error_fraction * range;
    return near ? std::abs(r - range) + range * std::abs(b - bearing)
                : std::numeric_limits<double>::infinity();
  }
};

// Whether (x, y) is within `threshold` of the line through p with unit normal n:
// |(x - p_x) n_x + (y - p_y) n_y| < threshold (Eigen's (q - p) . n of 2-vectors).
inline bool NearLine(double x, double y, double p_x, double p_y, double n_x, double n_y,
                     double threshold) {
  return std::abs((x - p_x) * n_x + (y - p_y) * n_y) < threshold;
}

// How many of n points are NearLine. Built for AVX-512 too and chosen at run time (no FMA:
// the same count).
__attribute__((target_clones("avx512f", "default"))) size_t CountNearLine(
    const double* __restrict x, const double* __restrict y, size_t n, double p_x, double p_y,
    double n_x, double n_y, double threshold) {
  size_t count = 0;
  for (size_t i = 0; i < n; ++i)
    count += NearLine(x[i], y[i], p_x, p_y, n_x, n_y, threshold) ? 1 : 0;
  return count;
}

}  // namespace

std::optional<std::array<int, 2>> FindTargetBeams(const LaserScanRecord& scan,
                                                  const Eigen::Vector3d& target_centroid_in_depth,
                                                  const LineExtractionOptions& options) {
  std::vector<std::pair<int, Eigen::Vector2d>> remaining = ScanPoints(scan);
  Random random(options.seed);
  const TargetDirection target(target_centroid_in_depth);
  double best_score = std::numeric_limits<double>::infinity();
  std::optional<std::array<int, 2>> best;
  std::vector<double> xs, ys;
  for (int round = 0; round < 12 && static_cast<int>(remaining.size()) >= options.min_points;
       ++round) {
    // RANSAC for the line with most inliers among the remaining points: each hypothesis
    // counted, the first with the largest count kept, its inliers listed once at the end.
    // The hypotheses are counted on the points' coordinates in two arrays (CountNearLine).
    xs.resize(remaining.size());
    ys.resize(remaining.size());
    for (size_t i = 0; i < remaining.size(); ++i) {
      xs[i] = remaining[i].second.x();
      ys[i] = remaining[i].second.y();
    }
    size_t best_count = 0;
    Eigen::Vector2d best_p = Eigen::Vector2d::Zero(), best_normal = Eigen::Vector2d::Zero();
    for (int iteration = 0; iteration < options.ransac_iterations; ++iteration) {
      const size_t a = random.Index(remaining.size()), b = random.Index(remaining.size());
      if (a == b) continue;
      const Eigen::Vector2d p = remaining[a].second, q = remaining[b].second;
      if ((q - p).norm() < 1e-3) continue;
      const Eigen::Vector2d direction = (q - p).normalized();
      const Eigen::Vector2d normal(-direction.y(), direction.x());
      const size_t count = CountNearLine(xs.data(), ys.data(), xs.size(), p.x(), p.y(), normal.x(),
                                         normal.y(), options.ransac_threshold);
      if (count > best_count) best_count = count, best_p = p, best_normal = normal;
    }
    std::vector<int> best_inliers;
    if (best_count > 0) {
      best_inliers.reserve(best_count);
      for (size_t i = 0; i < remaining.size(); ++i) {
        if (NearLine(xs[i], ys[i], best_p.x(), best_p.y(), best_normal.x(), best_normal.y(),
                     options.ransac_threshold))
          best_inliers.push_back(static_cast<int>(i));
      }
    }
    if (static_cast<int>(best_inliers.size()) < options.min_points) break;
    // Contiguous runs of inliers along the beam index.
    size_t start = 0;
    for (size_t i = 1; i <= best_inliers.size(); ++i) {
      const bool split = i == best_inliers.size() ||
                         remaining[best_inliers[i]].first - remaining[best_inliers[i - 1]].first >
                             options.max_gap_beams + 1;
      if (!split) continue;
      const int count = static_cast<int>(i - start);
      const Eigen::Vector2d first = remaining[best_inliers[start]].second;
      const Eigen::Vector2d last = remaining[best_inliers[i - 1]].second;
      if (count >= options.min_points && (last - first).norm() >= options.min_length) {
        Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
        for (size_t k = start; k < i; ++k) centroid += remaining[best_inliers[k]].second;
        centroid /= count;
        const double score = target.Score(centroid, options);
        if (score < best_score) {
          best_score = score;
          best = std::array<int, 2>{remaining[best_inliers[start]].first,
                                    remaining[best_inliers[i - 1]].first};
        }
      }
      start = i;
    }
    // Remove this line's inliers and look for the next.
    std::vector<std::pair<int, Eigen::Vector2d>> next;
    size_t k = 0;
    for (size_t i = 0; i < remaining.size(); ++i) {
      if (k < best_inliers.size() && best_inliers[k] == static_cast<int>(i)) {
        ++k;
        continue;
      }
      next.push_back(remaining[i]);
    }
    remaining.swap(next);
  }
  return best;
}

std::vector<std::array<int, 2>> SplitScanSegments(const LaserScanRecord& scan,
                                                  const LineExtractionOptions& options) {
  const std::vector<std::pair<int, Eigen::Vector2d>> points = ScanPoints(scan);
  const double increment = scan.angles.size() > 1 ? std::abs(scan.angles[1] - scan.angles[0]) : 0.0;
  // Split [first, last] (indices into points) at its farthest point, recursively.
  std::vector<std::array<size_t, 2>> pieces, stack;
  size_t start = 0;
  for (size_t i = 1; i <= points.size(); ++i) {
    const bool split = i == points.size() ||
                       points[i].first - points[i - 1].first > options.max_gap_beams + 1 ||
                       (points[i].second - points[i - 1].second).norm() >
                           0.1 + 5.0 * points[i].second.norm() * increment;
    if (!split) continue;
    stack.push_back({start, i - 1});
    start = i;
    while (!stack.empty()) {
      const auto [first, last] = stack.back();
      stack.pop_back();
      const Eigen::Vector2d a = points[first].second, b = points[last].second;
      const Eigen::Vector2d chord = b - a;
      const double length = chord.norm();
      size_t farthest = first;
      double distance = 0.0;
      if (length > 1e-9 && last > first + 1) {
        const Eigen::Vector2d normal(-chord.y() / length, chord.x() / length);
        for (size_t k = first + 1; k < last; ++k) {
          const double d = std::abs((points[k].second - a).dot(normal));
          if (d > distance) distance = d, farthest = k;
        }
      }
      if (distance > options.ransac_threshold) {
        stack.push_back({farthest + 1, last});  // the first half is taken first (stack order)
        stack.push_back({first, farthest});
      } else {
        pieces.push_back({first, last});
      }
    }
  }
  // Merge: neighbouring pieces of one run whose union is within the threshold of its own
  // least-squares line are one segment (a chessboard's crenels bend the chords that split
  // its line into pieces; a mixed pixel is off the line and stays apart).
  const auto deviation_of = [&points](size_t first, size_t last) {
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    for (size_t k = first; k <= last; ++k) centroid += points[k].second;
    centroid /= static_cast<double>(last - first + 1);
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    for (size_t k = first; k <= last; ++k)
      scatter += (points[k].second - centroid) * (points[k].second - centroid).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
    const Eigen::Vector2d normal = solver.eigenvectors().col(0);
    double deviation = 0.0;
    for (size_t k = first; k <= last; ++k)
      deviation = std::max(deviation, std::abs((points[k].second - centroid).dot(normal)));
    return deviation;
  };
  std::vector<std::array<size_t, 2>> merged;
  for (const std::array<size_t, 2>& piece : pieces) {
    if (!merged.empty() && merged.back()[1] + 1 == piece[0] &&
        points[piece[0]].first - points[merged.back()[1]].first <= options.max_gap_beams + 1 &&
        deviation_of(merged.back()[0], piece[1]) <= options.ransac_threshold) {
      merged.back()[1] = piece[1];
    } else {
      merged.push_back(piece);
    }
  }
  std::vector<std::array<int, 2>> segments;
  for (const auto& [first, last] : merged) {
    if (static_cast<int>(last - first + 1) < options.min_points) continue;
    if ((points[last].second - points[first].second).norm() < options.min_length) continue;
    segments.push_back({points[first].first, points[last].first});
  }
  return segments;
}

std::optional<std::array<int, 2>> NearestScanSegment(
    const LaserScanRecord& scan, const std::vector<std::array<int, 2>>& segments,
    const Eigen::Vector3d& target_centroid_in_camera, const LineExtractionOptions& options) {
  const TargetDirection target(target_centroid_in_camera);
  double best_score = std::numeric_limits<double>::infinity();
  std::optional<std::array<int, 2>> best;
  for (const std::array<int, 2>& segment : segments) {
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    int count = 0;
    for (int beam = segment[0]; beam <= segment[1]; ++beam) {
      if (!scan.ranges[beam] || *scan.ranges[beam] <= 0.0) continue;
      centroid += *scan.ranges[beam] *
                  Eigen::Vector2d(std::cos(scan.angles[beam]), std::sin(scan.angles[beam]));
      ++count;
    }
    if (count == 0) continue;
    centroid /= count;
    const double score = target.Score(centroid, options);
    if (score < best_score) best_score = score, best = segment;
  }
  return best;
}

std::optional<LineFit> FitTargetLine(const LaserScanRecord& scan,
                                     const std::optional<std::array<int, 2>>& beams,
                                     const Eigen::Vector3d& target_centroid_in_camera,
                                     const LineExtractionOptions& options, std::string* problem) {
  const std::optional<std::array<int, 2>> target_beams =
      beams ? beams : FindTargetBeams(scan, target_centroid_in_camera, options);
  if (!target_beams) {
    *problem = "no laser segment matches the target";
    return std::nullopt;
  }
  std::optional<LineFit> line = FitLine(scan, *target_beams, options);
  if (!line) *problem = "too few laser points on the target";
  return line;
}

}  // namespace lkcalib
