// FuseScan on a depth frame ray-cast here from an analytic scene: a table apron the laser
// passes under, a wall both sensors see, and the floor, with the camera 10 cm above the
// laser looking along its x axis.
#include "lkcalib/fusion/fuse_scan.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fusion/room_scene.h"

namespace lkcalib {
namespace {

RigidTransform DepthFromLaser() { return fusion_test::RoomDepthFromLaser(); }
DepthImage RenderScene(const DepthIntrinsics& k) { return fusion_test::RenderRoom(k); }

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
