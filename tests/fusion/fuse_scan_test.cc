// FuseScan on a depth frame ray-cast here from an analytic scene: a table apron the laser
// passes under, a wall both sensors see, and the floor, with the camera 10 cm above the
// laser looking along its x axis.
#include "lkcalib/fusion/fuse_scan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "fusion/room_scene.h"

namespace lkcalib {
namespace {

RigidTransform DepthFromLaser() { return fusion_test::RoomDepthFromLaser(); }
DepthImage RenderScene(const DepthIntrinsics& k) { return fusion_test::RenderRoom(k); }

// The room seen by the default depth camera, and an empty scan of the default laser.
class RoomScan : public ::testing::Test {
 protected:
  RoomScan() { laser.ranges.resize(geometry.beams); }
  const DepthIntrinsics k;
  const DepthImage depth = RenderScene(k);
  LaserGeometry geometry;
  LaserScanRecord laser;
};

TEST_F(RoomScan, TheApronTheLaserPassesUnderIsSeenAndTheFloorIsNot) {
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

TEST_F(RoomScan, ADepthUnitCorrectionIsAppliedToEveryPoint) {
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

// A band that holds the floor (from 1 m below the laser) fills the beams ahead with floor
// returns; the floor's plane given, they are dropped and the apron and the wall remain.
TEST(FuseScan, AFloorPlaneDropsTheFloorWhateverTheBand) {
  const DepthIntrinsics k;
  const DepthImage depth = RenderScene(k);
  const LaserGeometry geometry;
  LaserScanRecord laser;
  laser.ranges.assign(geometry.beams, std::nullopt);
  FusionOptions options;
  options.min_height = -1.0;
  options.max_height = 1.0;
  const int centre = static_cast<int>(std::lround(-geometry.angle_min / geometry.angle_increment));
  const FusedScan with_floor = FuseScan(depth, k, DepthFromLaser(), geometry, laser, options);
  // Straight ahead the nearest return is the floor, well before the apron at 2 m.
  EXPECT_LT(with_floor.depth_ranges[centre], 1.5);
  options.floor_in_laser = Plane{Eigen::Vector3d::UnitZ(), -0.3};
  options.floor_clearance = 0.05;
  const FusedScan without = FuseScan(depth, k, DepthFromLaser(), geometry, laser, options);
  EXPECT_NEAR(without.depth_ranges[centre], 2.0, 0.01);  // the apron
  // Beside the apron (|y| > 0.5 at x = 2, inside the view): the wall at 3 m.
  const int side =
      centre + static_cast<int>(std::lround(std::atan(0.8 / 3.0) / geometry.angle_increment));
  EXPECT_NEAR(without.depth_ranges[side], 3.0 / std::cos(std::atan(0.8 / 3.0)), 0.02);
}

// FuseScan (float, vectorised, a polynomial atan2) against the definition computed here in
// double with std::atan2, on random depth and a random calibration: for every beam the
// fused depth range lies between the nearest point that may fall in the beam (within
// 1e-5 rad of its edges, 1e-5 m of the band and the range limits: where float rounding
// may decide) and the nearest that surely does. With and without a unit correction, and
// with a pixel stride.
TEST(FuseScan, MatchesItsDefinitionInDoubleOnRandomDepth) {
  const DepthIntrinsics k;
  const LaserGeometry geometry;
  std::mt19937 random(2026);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  DepthImage depth{k.width, k.height,
                   std::vector<std::uint16_t>(static_cast<size_t>(k.width) * k.height)};
  for (std::uint16_t& value : depth.values) {
    value = uniform(random) < 0.1 ? 0 : static_cast<std::uint16_t>(400 + 7600 * uniform(random));
  }
  RigidTransform depth_from_laser = DepthFromLaser();
  depth_from_laser.rotation =
      depth_from_laser.rotation *
      Eigen::AngleAxisd(0.05, Eigen::Vector3d(0.3, -0.8, 0.5).normalized()).toRotationMatrix();
  depth_from_laser.translation = Eigen::Vector3d(0.02, 0.11, -0.03);
  LaserScanRecord laser;
  laser.ranges.assign(geometry.beams, std::nullopt);
  FusionOptions options;
  options.min_height = -0.3;
  options.max_height = 0.4;
  options.range_min = 0.5;
  options.range_max = 6.0;
  DepthUnitCorrection unit;
  unit.correction.scale = 1.02;
  unit.correction.disparity_offset_px = 0.2;
  unit.baseline_focal = k.baseline * k.fx;
  for (int stride : {1, 3}) {
    for (bool with_unit : {false, true}) {
      options.pixel_stride = stride;
      const std::optional<DepthUnitCorrection> correction =
          with_unit ? std::optional<DepthUnitCorrection>(unit) : std::nullopt;
      const FusedScan fused =
          FuseScan(depth, k, depth_from_laser, geometry, laser, options, correction);
      const double inf = std::numeric_limits<double>::infinity();
      std::vector<double> surely(geometry.beams, inf), maybe(geometry.beams, inf);
      const Eigen::Matrix3d rt = depth_from_laser.rotation.transpose();
      const double eps = 1e-5;
      for (int v = 0; v < k.height; v += stride) {
        for (int u = 0; u < k.width; u += stride) {
          const std::uint16_t value = depth.values[static_cast<size_t>(v) * k.width + u];
          if (value == 0) continue;
          const double z = value * k.depth_scale;
          Eigen::Vector3d p((u - k.cx) / k.fx * z, (v - k.cy) / k.fy * z, z);
          if (with_unit && !CorrectPoint(p, unit.correction, unit.baseline_focal, &p)) continue;
          const Eigen::Vector3d q = rt * (p - depth_from_laser.translation);
          const double r = std::hypot(q.x(), q.y());
          const double x =
              (std::atan2(q.y(), q.x()) - geometry.angle_min) / geometry.angle_increment + 0.5;
          const bool in_band = q.z() >= options.min_height + eps &&
                               q.z() <= options.max_height - eps && r >= options.range_min + eps &&
                               r <= options.range_max - eps;
          const bool near_band = q.z() >= options.min_height - eps &&
                                 q.z() <= options.max_height + eps &&
                                 r >= options.range_min - eps && r <= options.range_max + eps;
          if (!near_band) continue;
          const double slack = eps / geometry.angle_increment;
          for (int b = static_cast<int>(std::floor(x - slack));
               b <= static_cast<int>(std::floor(x + slack)); ++b) {
            if (b < 0 || b >= geometry.beams) continue;
            maybe[b] = std::min(maybe[b], r);
          }
          const int b = static_cast<int>(std::floor(x));
          if (in_band && std::floor(x - slack) == std::floor(x + slack) && b >= 0 &&
              b < geometry.beams) {
            surely[b] = std::min(surely[b], r);
          }
        }
      }
      int filled = 0;
      for (int b = 0; b < geometry.beams; ++b) {
        const double d = fused.depth_ranges[b];
        filled += std::isfinite(d);
        EXPECT_GE(d, maybe[b] * (1 - 1e-5)) << "beam " << b << " stride " << stride;
        EXPECT_LE(d, surely[b] * (1 + 1e-5)) << "beam " << b << " stride " << stride;
      }
      EXPECT_GT(filled, 80) << stride << " " << with_unit;  // the camera's ~57 deg
    }
  }
}

}  // namespace
}  // namespace lkcalib
