#include "lkcalib/fusion/fuse_scan.h"

#include <cmath>
#include <limits>

namespace lkcalib {

namespace {

// atan2 in float to within 2e-6 rad (a beam is 6e-3 rad: a point can only change bin
// within 2e-6 rad of a bin's edge), several times faster than std::atan2: a degree-11
// odd minimax polynomial of atan on [-1, 1], then the octant.
float FastAtan2(float y, float x) {
  const float ax = std::abs(x), ay = std::abs(y);
  const float small = std::min(ax, ay), large = std::max(ax, ay);
  if (large == 0.0F) return 0.0F;
  const float t = small / large;
  const float t2 = t * t;
  float a = ((((-0.0117212F * t2 + 0.05265332F) * t2 - 0.11643287F) * t2 + 0.19354346F) * t2 -
             0.33262347F) *
                t2 +
            0.99997726F;
  a *= t;
  if (ay > ax) a = static_cast<float>(M_PI_2) - a;
  if (x < 0.0F) a = static_cast<float>(M_PI) - a;
  return y < 0.0F ? -a : a;
}

}  // namespace

FusedScan FuseScan(const DepthImage& depth, const DepthIntrinsics& intrinsics,
                   const RigidTransform& depth_from_laser, const LaserGeometry& geometry,
                   const LaserScanRecord& laser, const FusionOptions& options,
                   const std::optional<DepthUnitCorrection>& unit) {
  const double inf = std::numeric_limits<double>::infinity();
  const auto beams = static_cast<size_t>(geometry.beams);
  FusedScan fused;
  std::vector<double> squared(beams, inf);  // squared ranges: one sqrt a beam, at the end
  // laser_from_depth: q = R^T p - R^T t, as one matrix and offset.
  const Eigen::Matrix3d rotation = depth_from_laser.rotation.transpose();
  const Eigen::Vector3d offset = -(rotation * depth_from_laser.translation);
  const int stride = std::max(1, options.pixel_stride);
  const double min_r2 = options.range_min * options.range_min;
  const double max_r2 = options.range_max * options.range_max;
  // A pixel's ray in the laser frame is a_u c0 + b_v c1 + c2 (c = columns of R^T); the
  // loop is in float (1e-7 relative: a micrometre at 8 m), the bins in double.
  const Eigen::Vector3f c0 = rotation.col(0).cast<float>();
  const Eigen::Vector3f c1 = rotation.col(1).cast<float>();
  const Eigen::Vector3f c2 = rotation.col(2).cast<float>();
  const Eigen::Vector3f offset_f = offset.cast<float>();
  std::vector<float> a_of_u(static_cast<size_t>(depth.width));
  for (int u = 0; u < depth.width; ++u)
    a_of_u[u] = static_cast<float>((u - intrinsics.cx) / intrinsics.fx);
  const auto min_z = static_cast<float>(options.min_height);
  const auto max_z = static_cast<float>(options.max_height);
  const auto min_r2_f = static_cast<float>(min_r2), max_r2_f = static_cast<float>(max_r2);
  const auto scale = static_cast<float>(intrinsics.depth_scale);
  const auto first = static_cast<float>(geometry.angle_min);
  const auto inverse_step = static_cast<float>(1.0 / geometry.angle_increment);
  const auto bins = static_cast<float>(beams);
  for (int v = 0; v < depth.height; v += stride) {
    const double y_over_z = (v - intrinsics.cy) / intrinsics.fy;
    const Eigen::Vector3f row = static_cast<float>(y_over_z) * c1 + c2;
    const std::uint16_t* values = depth.values.data() + static_cast<size_t>(v) * depth.width;
    for (int u = 0; u < depth.width; u += stride) {
      const std::uint16_t value = values[u];
      if (value == 0) continue;
      Eigen::Vector3f q;
      if (unit) {
        const double z = value * intrinsics.depth_scale;
        Eigen::Vector3d point((u - intrinsics.cx) / intrinsics.fx * z, y_over_z * z, z);
        if (!CorrectPoint(point, unit->correction, unit->baseline_focal, &point)) continue;
        q = (rotation * point + offset).cast<float>();
      } else {
        const float z = static_cast<float>(value) * scale;
        q = z * (a_of_u[u] * c0 + row) + offset_f;
      }
      if (q.z() < min_z || q.z() > max_z) continue;
      const float r2 = q.x() * q.x() + q.y() * q.y();
      if (r2 < min_r2_f || r2 > max_r2_f) continue;
      // The nearest beam centre: floor(x + 1/2), truncation once x + 1/2 is known >= 0.
      const float bin = (FastAtan2(q.y(), q.x()) - first) * inverse_step + 0.5F;
      if (!(bin >= 0.0F && bin < bins)) continue;
      double& best = squared[static_cast<size_t>(bin)];
      if (r2 < best) best = r2;
    }
  }
  fused.depth_ranges.resize(beams);
  for (size_t i = 0; i < beams; ++i) fused.depth_ranges[i] = std::sqrt(squared[i]);
  fused.ranges.assign(beams, inf);
  fused.source.assign(beams, RangeSource::kNone);
  for (size_t i = 0; i < beams; ++i) {
    const double l = i < laser.ranges.size() && laser.ranges[i] ? *laser.ranges[i] : inf;
    const double k = fused.depth_ranges[i];
    if (l <= k && std::isfinite(l)) {
      fused.ranges[i] = l;
      fused.source[i] = RangeSource::kLaser;
    } else if (std::isfinite(k)) {
      fused.ranges[i] = k;
      fused.source[i] = RangeSource::kDepth;
    }
  }
  return fused;
}

}  // namespace lkcalib
