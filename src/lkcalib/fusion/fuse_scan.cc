#include "lkcalib/fusion/fuse_scan.h"

#include <cmath>
#include <limits>

namespace lkcalib {

namespace {

// atan2 in float to within 2e-6 rad (a beam is 6e-3 rad: a point can only change bin
// within 2e-6 rad of a bin's edge): a degree-11 odd minimax polynomial of atan on
// [-1, 1], then the octant, written without branches so that a row of pixels is
// computed four or eight at a time.
inline __attribute__((always_inline)) float FastAtan2(float y, float x) {
  const float ax = std::fabs(x), ay = std::fabs(y);
  const float small = ax < ay ? ax : ay;
  const float large_raw = ax < ay ? ay : ax;
  const float large = large_raw > 1e-30F ? large_raw : 1e-30F;  // atan2(0, 0) = 0
  const float t = small / large;
  const float t2 = t * t;
  float a = ((((-0.0117212F * t2 + 0.05265332F) * t2 - 0.11643287F) * t2 + 0.19354346F) * t2 -
             0.33262347F) *
                t2 +
            0.99997726F;
  a *= t;
  a = ay > ax ? static_cast<float>(M_PI_2) - a : a;
  a = x < 0.0F ? static_cast<float>(M_PI) - a : a;
  return y < 0.0F ? -a : a;
}

// Which beam a point in the laser frame falls in: the nearest beam centre,
// floor(x + 1/2), or -1 when the point is outside the height band or the ranges.
// With a floor plane, also when it is less than the clearance above the floor (without
// one the floor test always passes: a zero normal and a floor far below).
struct BinRule {
  float min_z, max_z, min_r2, max_r2, first, inverse_step, bins;
  float floor_x = 0.0F, floor_y = 0.0F, floor_z = 0.0F, floor_d = -1e30F, clearance = 0.0F;
  float Bin(float qx, float qy, float qz, float r2) const {
    const float bin = (FastAtan2(qy, qx) - first) * inverse_step + 0.5F;
    const float above_floor = floor_x * qx + floor_y * qy + floor_z * qz - floor_d;
    // Bitwise, not short-circuit: no branch in the row loop.
    const bool kept =
        static_cast<bool>((qz >= min_z) & (qz <= max_z) & (r2 >= min_r2) & (r2 <= max_r2) &
                          (bin >= 0.0F) & (bin < bins) & (above_floor >= clearance));
    return kept ? bin : -1.0F;
  }
};

// One image row: per pixel k the ray a_k + row (laser frame, per unit depth), the point
// z (a_k + row) + offset, its beam (`dropped` when outside the band or the ranges, or
// without depth) and squared range. Branch free, in float; built for AVX2 too and chosen
// at run time (no FMA in either, so both give the same bits).
__attribute__((target_clones("avx2", "default"))) void RowBins(
    int columns, const float* __restrict z_of, const float* __restrict ax,
    const float* __restrict ay, const float* __restrict az, const float row[3],
    const float offset[3], const BinRule& rule, int dropped, int* __restrict row_bin,
    float* __restrict row_r2) {
  for (int k = 0; k < columns; ++k) {
    const float z = z_of[k];
    const float qx = z * (ax[k] + row[0]) + offset[0];
    const float qy = z * (ay[k] + row[1]) + offset[1];
    const float qz = z * (az[k] + row[2]) + offset[2];
    const float r2 = qx * qx + qy * qy;
    const float bin = rule.Bin(qx, qy, qz, r2);
    const int beam = static_cast<int>(bin);                    // truncation: floor for bin >= 0
    row_bin[k] = (bin >= 0.0F) & (z > 0.0F) ? beam : dropped;  // z 0: no depth
    row_r2[k] = r2;
  }
}

}  // namespace

FusedScan FuseScan(const DepthImage& depth, const DepthIntrinsics& intrinsics,
                   const RigidTransform& depth_from_laser, const LaserGeometry& geometry,
                   const LaserScanRecord& laser, const FusionOptions& options,
                   const std::optional<DepthUnitCorrection>& unit) {
  const double inf = std::numeric_limits<double>::infinity();
  const auto beams = static_cast<size_t>(geometry.beams);
  FusedScan fused;
  // Squared ranges in the scan plane, the nearest a beam: one sqrt a beam, at the end.
  std::vector<float> squared(beams, std::numeric_limits<float>::infinity());
  // laser_from_depth: q = R^T p - R^T t, as one matrix and offset.
  const Eigen::Matrix3d rotation = depth_from_laser.rotation.transpose();
  const Eigen::Vector3d offset = -(rotation * depth_from_laser.translation);
  const int stride = std::max(1, options.pixel_stride);
  BinRule rule{static_cast<float>(options.min_height),
               static_cast<float>(options.max_height),
               static_cast<float>(options.range_min * options.range_min),
               static_cast<float>(options.range_max * options.range_max),
               static_cast<float>(geometry.angle_min),
               static_cast<float>(1.0 / geometry.angle_increment),
               static_cast<float>(beams)};
  if (options.floor_in_laser) {
    const Plane& plane = *options.floor_in_laser;
    rule.floor_x = static_cast<float>(plane.normal.x());
    rule.floor_y = static_cast<float>(plane.normal.y());
    rule.floor_z = static_cast<float>(plane.normal.z());
    rule.floor_d = static_cast<float>(plane.distance);
    rule.clearance = static_cast<float>(options.floor_clearance);
  }
  auto keep = [&](float bin, float r2) {
    if (bin < 0.0F) return;
    float& best = squared[static_cast<size_t>(bin)];  // truncation: bin >= 0
    best = r2 < best ? r2 : best;
  };
  const int columns = (depth.width + stride - 1) / stride;
  if (unit) {
    for (int v = 0; v < depth.height; v += stride) {
      const double y_over_z = (v - intrinsics.cy) / intrinsics.fy;
      for (int u = 0; u < depth.width; u += stride) {
        const std::uint16_t value = depth.values[static_cast<size_t>(v) * depth.width + u];
        if (value == 0) continue;
        const double z = value * intrinsics.depth_scale;
        Eigen::Vector3d point((u - intrinsics.cx) / intrinsics.fx * z, y_over_z * z, z);
        if (!CorrectPoint(point, unit->correction, unit->baseline_focal, &point)) continue;
        const Eigen::Vector3f q = (rotation * point + offset).cast<float>();
        const float r2 = q.x() * q.x() + q.y() * q.y();
        keep(rule.Bin(q.x(), q.y(), q.z(), r2), r2);
      }
    }
  } else {
    // A pixel's ray in the laser frame is a_u c0 + b_v c1 + c2 (c = columns of R^T): per
    // column the c0 term, per row the rest. Float throughout (1e-7 relative: a micrometre
    // at 8 m); a row is binned branch-free, then scattered.
    std::vector<float> ax(static_cast<size_t>(columns)), ay(ax.size()), az(ax.size());
    for (int k = 0; k < columns; ++k) {
      const double a = (k * stride - intrinsics.cx) / intrinsics.fx;
      ax[k] = static_cast<float>(a * rotation(0, 0));
      ay[k] = static_cast<float>(a * rotation(1, 0));
      az[k] = static_cast<float>(a * rotation(2, 0));
    }
    const float offset_f[3] = {static_cast<float>(offset.x()), static_cast<float>(offset.y()),
                               static_cast<float>(offset.z())};
    // Slot `beams` of each copy is where the dropped points go.
    std::vector<float> lanes(4 * (beams + 1), std::numeric_limits<float>::infinity());
    std::vector<float> z_of(ax.size());
    std::vector<int> row_bin(ax.size());
    std::vector<float> row_r2(ax.size());
    const auto scale = static_cast<float>(intrinsics.depth_scale);
    const int dropped = static_cast<int>(beams);
    for (int v = 0; v < depth.height; v += stride) {
      const double b = (v - intrinsics.cy) / intrinsics.fy;
      const Eigen::Vector3d row_d = b * rotation.col(1) + rotation.col(2);
      const float row[3] = {static_cast<float>(row_d.x()), static_cast<float>(row_d.y()),
                            static_cast<float>(row_d.z())};
      const std::uint16_t* values = depth.values.data() + static_cast<size_t>(v) * depth.width;
      for (int k = 0; k < columns; ++k)
        z_of[k] = static_cast<float>(values[static_cast<size_t>(k) * stride]) * scale;
      RowBins(columns, z_of.data(), ax.data(), ay.data(), az.data(), row, offset_f, rule, dropped,
              row_bin.data(), row_r2.data());
      // Neighbouring pixels mostly fall in the same beam: four copies of the bins, pixel k
      // in copy k % 4, so that a store is not waited for by the next pixel's load.
      for (int k = 0; k < columns; ++k) {
        float& best = lanes[static_cast<size_t>(k & 3) * (beams + 1) + row_bin[k]];
        best = row_r2[k] < best ? row_r2[k] : best;
      }
    }
    for (size_t lane = 0; lane < 4; ++lane) {
      for (size_t i = 0; i < beams; ++i)
        squared[i] = std::min(squared[i], lanes[lane * (beams + 1) + i]);
    }
  }
  fused.depth_ranges.resize(beams);
  for (size_t i = 0; i < beams; ++i) fused.depth_ranges[i] = std::sqrt(double{squared[i]});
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
