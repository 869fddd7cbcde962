// FuseScan on a depth frame ray-cast here from an analytic scene: a table apron the laser
// passes under, a wall both sensors see, and the floor, with the camera 10 cm above the
// laser looking along its x axis.
#include "lkcalib/fusion/fuse_scan.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lkcalib {
namespace {

// p_depth = R p_laser + t: camera z = laser x, camera x = -laser y, camera y = -laser z;
// the laser's origin is 0.1 m below the camera (camera y down).
RigidTransform DepthFromLaser() {
  RigidTransform transform;
  transform.rotation << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  transform.translation = Eigen::Vector3d(0, 0.1, 0);
  return transform;
}

// The depth image of: the floor (laser z = -0.3), a wall at laser x = 3, and an apron
// (x = 2, |y| < 0.5, 0.4 < z < 0.6).
DepthImage RenderScene(const DepthIntrinsics& k) {
  const RigidTransform depth_from_laser = DepthFromLaser();
  const Eigen::Matrix3d laser_from_depth = depth_from_laser.rotation.transpose();
  const Eigen::Vector3d origin = laser_from_depth * -depth_from_laser.translation;
  DepthImage image{k.width, k.height, std::vector<std::uint16_t>(k.width * k.height, 0)};
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3d ray =
          laser_from_depth * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      double best = INFINITY;
      if (ray.z() < 0) best = std::min(best, (-0.3 - origin.z()) / ray.z());
      best = std::min(best, (3.0 - origin.x()) / ray.x());
      const double s = (2.0 - origin.x()) / ray.x();
      const Eigen::Vector3d hit = origin + s * ray;
      if (std::abs(hit.y()) < 0.5 && hit.z() > 0.4 && hit.z() < 0.6) best = std::min(best, s);
      // The ray's camera z is 1 a unit of s: s is the depth.
      if (best < 65.0)
        image.values[v * k.width + u] = static_cast<std::uint16_t>(std::lround(best * 1000));
    }
  }
  return image;
}

TEST(FuseScan, TheApronTheLaserPassesUnderIsSeenAndTheFloorIsNot) {
  const DepthIntrinsics k;
  const DepthImage depth = RenderScene(k);
  LaserGeometry geometry;
  LaserScanRecord laser;
  laser.ranges.resize(geometry.beams);
  laser.angles.resize(geometry.beams);
  for (int i = 0; i < geometry.beams; ++i) {
    const double angle = geometry.angle_min + i * geometry.angle_increment;
    laser.angles[i] = angle;
    // The laser sees the wall at x = 3 where it is in front of it, nothing else.
    if (std::abs(angle) < 0.6) laser.ranges[i] = 3.0 / std::cos(angle);
  }
  FusionOptions options;
  options.min_height = -0.25;  // the floor is at -0.3
  options.max_height = 0.8;
  const FusedScan fused = FuseScan(depth, k, DepthFromLaser(), geometry, laser, options);
  int apron_beams = 0, wall_beams = 0;
  for (int i = 0; i < geometry.beams; ++i) {
    const double angle = geometry.angle_min + i * geometry.angle_increment;
    const double apron = 2.0 / std::cos(angle);
    if (std::abs(std::tan(angle)) * 2.0 < 0.45) {  // inside the apron's width, with margin
      ++apron_beams;
      EXPECT_EQ(fused.source[i], RangeSource::kDepth) << i;
      EXPECT_NEAR(fused.ranges[i], apron, 0.01) << i;
    } else if (std::abs(angle) < 0.45 && std::abs(std::tan(angle)) * 2.0 > 0.55) {
      ++wall_beams;  // beside the apron: the wall, from both; the laser's is kept on a tie
      EXPECT_NEAR(fused.ranges[i], 3.0 / std::cos(angle), 0.01) << i;
      EXPECT_NEAR(fused.depth_ranges[i], 3.0 / std::cos(angle), 0.01) << i;
    }
    if (std::abs(angle) > 1.2) {  // outside the camera's view: only the laser (nothing)
      EXPECT_TRUE(std::isinf(fused.depth_ranges[i])) << i;
      EXPECT_EQ(fused.source[i], RangeSource::kNone) << i;
    }
  }
  EXPECT_GT(apron_beams, 30);
  EXPECT_GT(wall_beams, 10);
  // With the floor inside the band, the floor points land in front of everything.
  options.min_height = -0.35;
  const FusedScan with_floor = FuseScan(depth, k, DepthFromLaser(), geometry, laser, options);
  const int centre = static_cast<int>(std::lround(-geometry.angle_min / geometry.angle_increment));
  EXPECT_LT(with_floor.ranges[centre], 1.5);
}

TEST(FuseScan, ADepthUnitCorrectionIsAppliedToEveryPoint) {
  const DepthIntrinsics k;
  const DepthImage depth = RenderScene(k);
  LaserGeometry geometry;
  LaserScanRecord laser;
  laser.ranges.resize(geometry.beams);
  FusionOptions options;
  options.min_height = -0.25;
  const int centre = static_cast<int>(std::lround(-geometry.angle_min / geometry.angle_increment));
  const double plain =
      FuseScan(depth, k, DepthFromLaser(), geometry, laser, options).ranges[centre];
  DepthUnitCorrection unit;
  unit.correction.scale = 1.02;
  unit.baseline_focal = k.baseline * k.fx;
  const double corrected =
      FuseScan(depth, k, DepthFromLaser(), geometry, laser, options, unit).ranges[centre];
  EXPECT_NEAR(corrected / plain, 1.02, 1e-3);
}

}  // namespace
}  // namespace lkcalib
