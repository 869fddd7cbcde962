#include "lkcalib/extraction/floor_plane.h"

#include <cmath>
#include <vector>

namespace lkcalib {

std::optional<FloorFit> FitFloorPlane(const DepthImage& depth, const DepthIntrinsics& k,
                                      const RigidTransform& depth_from_laser,
                                      const FloorOptions& options,
                                      const std::optional<DepthUnitCorrection>& unit) {
  const RigidTransform laser_from_depth = depth_from_laser.Inverse();
  const int stride = std::max(1, options.pixel_stride);
  std::vector<Eigen::Vector3d> below;
  for (int v = 0; v < depth.height; v += stride) {
    for (int u = 0; u < depth.width; u += stride) {
      const std::uint16_t value = depth.values[static_cast<size_t>(v) * depth.width + u];
      if (value == 0) continue;
      const double z = value * k.depth_scale;
      Eigen::Vector3d p(z * (u - k.cx) / k.fx, z * (v - k.cy) / k.fy, z);
      if (unit && !CorrectPoint(p, unit->correction, unit->baseline_focal, &p)) continue;
      const Eigen::Vector3d q = laser_from_depth * p;
      if (q.z() < 0.0) below.push_back(q);
    }
  }
  PlaneExtractionOptions ransac;
  ransac.distance_threshold = options.distance_threshold;
  ransac.max_iterations = options.max_iterations;
  ransac.min_inliers = options.min_inliers;
  const double min_cosine = std::cos(options.max_tilt_deg * M_PI / 180.0);
  std::optional<FloorFit> best;
  for (int attempt = 0; attempt < 3; ++attempt) {
    std::vector<int> inliers;
    const std::optional<PlaneFit> fit = FitPlaneRansac(below, ransac, &inliers);
    if (!fit) break;
    Plane plane = fit->plane_in_depth;  // here: in the laser frame (the points' frame)
    if (plane.normal.z() < 0) plane = Plane{-plane.normal, -plane.distance};
    if (plane.normal.z() >= min_cosine && plane.distance < 0 &&
        (!best || fit->num_inliers > best->num_inliers)) {
      best = FloorFit{plane, fit->num_inliers, fit->rms,
                      std::acos(std::min(1.0, plane.normal.z())) * 180.0 / M_PI};
    }
    std::vector<char> taken(below.size(), 0);
    for (int i : inliers) taken[i] = 1;
    std::vector<Eigen::Vector3d> rest;
    for (size_t i = 0; i < below.size(); ++i) {
      if (!taken[i]) rest.push_back(below[i]);
    }
    below.swap(rest);
  }
  return best;
}

}  // namespace lkcalib
