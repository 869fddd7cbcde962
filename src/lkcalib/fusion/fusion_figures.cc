#include "lkcalib/fusion/fusion_figures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "lkcalib/common/format.h"
#include "lkcalib/common/median.h"

namespace lkcalib {
namespace {

const cv::Scalar kLaser(200, 90, 20);    // blue (BGR)
const cv::Scalar kDepth(0, 140, 255);    // orange
const cv::Scalar kFused(40, 160, 40);    // green
const cv::Scalar kTruth(150, 150, 150);  // grey
const cv::Scalar kInk(30, 30, 30);

Picture ToPicture(const cv::Mat& bgr) {
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  Picture picture;
  picture.width = rgb.cols;
  picture.height = rgb.rows;
  picture.rgb.assign(rgb.data, rgb.data + rgb.total() * rgb.elemSize());  // continuous
  return picture;
}

void Text(cv::Mat* image, const std::string& text, cv::Point at, const cv::Scalar& colour,
          double size = 0.5) {
  cv::putText(*image, text, at, cv::FONT_HERSHEY_SIMPLEX, size, colour, 1, cv::LINE_AA);
}

}  // namespace

Picture TopDownMap(const LaserGeometry& geometry, const LaserScanRecord& laser,
                   const FusedScan& fused, const std::vector<std::optional<double>>* truth,
                   const std::string& title) {
  const int size = 800;
  const double metres_per_px = 0.0125;  // 10 m across
  cv::Mat image(size, size, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Point centre(size / 2, size / 2);
  auto pixel = [&](double x, double y) {  // laser frame: x up, y left
    return cv::Point(static_cast<int>(std::lround(centre.x - y / metres_per_px)),
                     static_cast<int>(std::lround(centre.y - x / metres_per_px)));
  };
  for (int metre = 1; metre <= 5; ++metre) {
    cv::circle(image, centre, static_cast<int>(metre / metres_per_px),
               metre == 4 ? kInk : cv::Scalar(225, 225, 225), 1, cv::LINE_AA);
  }
  Text(&image, "4 m", pixel(4.0 * std::cos(0.6), 4.0 * std::sin(0.6)) + cv::Point(4, -4), kInk);
  auto point_of = [&](int beam, double range) {
    const double angle = geometry.angle_min + beam * geometry.angle_increment;
    return pixel(range * std::cos(angle), range * std::sin(angle));
  };
  const int beams = geometry.beams;
  if (truth != nullptr) {
    for (int i = 0; i < beams && i < static_cast<int>(truth->size()); ++i) {
      if ((*truth)[i]) cv::circle(image, point_of(i, *(*truth)[i]), 4, kTruth, 1, cv::LINE_AA);
    }
  }
  for (int i = 0; i < beams; ++i) {
    if (i < static_cast<int>(laser.ranges.size()) && laser.ranges[i])
      cv::circle(image, point_of(i, *laser.ranges[i]), 3, kLaser, cv::FILLED, cv::LINE_AA);
    if (std::isfinite(fused.depth_ranges[i]))
      cv::circle(image, point_of(i, fused.depth_ranges[i]), 3, kDepth, cv::FILLED, cv::LINE_AA);
  }
  // On top, the fused scan as a line through consecutive returns (broken at gaps and jumps;
  // a lone return as a dot).
  for (int i = 0; i < beams; ++i) {
    const double here = fused.ranges[i];
    if (!std::isfinite(here)) continue;
    const bool joined_before =
        i > 0 && std::isfinite(fused.ranges[i - 1]) && std::abs(fused.ranges[i - 1] - here) < 0.15;
    const bool joined_after = i + 1 < beams && std::isfinite(fused.ranges[i + 1]) &&
                              std::abs(fused.ranges[i + 1] - here) < 0.15;
    if (joined_before) {
      cv::line(image, point_of(i - 1, fused.ranges[i - 1]), point_of(i, here), kFused, 2,
               cv::LINE_AA);
    } else if (!joined_after) {
      cv::circle(image, point_of(i, here), 1, kFused, cv::FILLED, cv::LINE_AA);
    }
  }
  // The robot: an arrow along its x axis.
  cv::arrowedLine(image, pixel(-0.25, 0.0), pixel(0.35, 0.0), kInk, 3, cv::LINE_AA, 0, 0.35);
  Text(&image, title, cv::Point(12, 24), kInk, 0.6);
  const std::pair<const char*, cv::Scalar> legend[] = {{"laser l(theta)", kLaser},
                                                       {"depth l_K(theta)", kDepth},
                                                       {"fused min(l, l_K)", kFused},
                                                       {"true obstacles", kTruth}};
  int row = 50;
  for (const auto& [label, colour] : legend) {
    if (truth == nullptr && colour == kTruth) continue;
    cv::circle(image, cv::Point(20, row - 5), 5, colour, cv::FILLED, cv::LINE_AA);
    Text(&image, label, cv::Point(32, row), kInk);
    row += 22;
  }
  Text(&image, "grid: 1 m circles; robot at the centre, x forward up", cv::Point(12, size - 14),
       kInk, 0.45);
  return ToPicture(image);
}

Picture LaserOverlay(const DepthImage& depth, const DepthIntrinsics& intrinsics,
                     const RigidTransform& depth_from_laser, const LaserGeometry& geometry,
                     const LaserScanRecord& laser, const std::optional<DepthUnitCorrection>& unit,
                     const std::string& title, OverlayStatistics* statistics) {
  const int width = depth.width, height = depth.height;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(0, 0, 0));
  // The pixel's depth (m), corrected by the unit's correction when given.
  auto pixel_z = [&](int u, int v) -> double {
    const std::uint16_t value = depth.values[static_cast<size_t>(v) * width + u];
    if (value == 0) return 0.0;
    const double z = value * intrinsics.depth_scale;
    if (!unit) return z;
    Eigen::Vector3d corrected;
    const Eigen::Vector3d measured((u - intrinsics.cx) / intrinsics.fx * z,
                                   (v - intrinsics.cy) / intrinsics.fy * z, z);
    return CorrectPoint(measured, unit->correction, unit->baseline_focal, &corrected)
               ? corrected.z()
               : 0.0;
  };
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const double z = pixel_z(u, v);
      if (z <= 0) continue;
      const double shade = 235.0 - 175.0 * std::clamp((z - 0.5) / 4.0, 0.0, 1.0);
      image.at<cv::Vec3b>(v, u) =
          cv::Vec3b(static_cast<std::uint8_t>(shade), static_cast<std::uint8_t>(shade),
                    static_cast<std::uint8_t>(shade));
    }
  }
  // A true point (X, Y, Z) is seen at x = s X / Z by a unit of depth scale s.
  const double scale = unit ? unit->correction.scale : 1.0;
  std::vector<double> distances;
  OverlayStatistics stats;
  const double full = 0.05;  // m: red from here on
  for (int i = 0; i < geometry.beams && i < static_cast<int>(laser.ranges.size()); ++i) {
    if (!laser.ranges[i]) continue;
    const double angle = geometry.angle_min + i * geometry.angle_increment;
    const Eigen::Vector3d p =
        depth_from_laser *
        Eigen::Vector3d(*laser.ranges[i] * std::cos(angle), *laser.ranges[i] * std::sin(angle), 0);
    if (!(p.z() > 0.1)) continue;
    const double u = intrinsics.fx * scale * p.x() / p.z() + intrinsics.cx;
    const double v = intrinsics.fy * scale * p.y() / p.z() + intrinsics.cy;
    const int iu = static_cast<int>(std::lround(u)), iv = static_cast<int>(std::lround(v));
    if (iu < 0 || iv < 0 || iu >= width || iv >= height) continue;
    ++stats.projected;
    const double z = pixel_z(iu, iv);
    cv::Scalar colour(255, 80, 0);  // blue: no depth there
    if (z > 0) {
      const double distance = std::abs(z - p.z());
      distances.push_back(distance);
      const double f = std::clamp(distance / full, 0.0, 1.0);
      colour = cv::Scalar(0, 255.0 * (1.0 - f), 255.0 * f);  // green to red
    }
    cv::circle(image, cv::Point(iu, iv), 2, colour, cv::FILLED, cv::LINE_AA);
  }
  stats.with_depth = static_cast<int>(distances.size());
  if (!distances.empty()) stats.median_m = UpperMedian(distances);
  // Colour bar and caption.
  for (int x = 0; x < 150; ++x) {
    const double f = x / 149.0;
    cv::line(image, cv::Point(width - 170 + x, height - 40),
             cv::Point(width - 170 + x, height - 30), cv::Scalar(0, 255.0 * (1.0 - f), 255.0 * f));
  }
  const cv::Scalar white(255, 255, 255);
  Text(&image, "0", cv::Point(width - 174, height - 14), white, 0.45);
  Text(&image, ">= 5 cm", cv::Point(width - 70, height - 14), white, 0.45);
  Text(&image, title, cv::Point(8, 20), white, 0.5);
  Text(&image,
       "laser points off the depth surface: median " + Fixed(100.0 * stats.median_m, 1) + " cm (" +
           std::to_string(stats.with_depth) + " points)",
       cv::Point(8, 42), white, 0.45);
  if (statistics != nullptr) *statistics = stats;
  return ToPicture(image);
}

}  // namespace lkcalib
