#include "sim/laser_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/sim_test_util.h"
#include "sim/simulator.h"
#include "sim/targets.h"

namespace lkcalib::sim {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

// The target 2 m ahead of the laser, turned by `yaw` about the vertical, the scan plane
// crossing it at t = cross_t; returns the scene's target index.
void TargetScene(const TargetConfig& target, double yaw, double cross_t, Scene* scene) {
  Rectangle board;
  Eigen::Matrix3d base;
  base << Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(-1, 0, 0);
  board.world_from_surface.rotation =
      Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * base;
  board.world_from_surface.translation =
      Eigen::Vector3d(2.0, 0, 0) - board.world_from_surface.rotation.col(0) * (target.width / 2) -
      board.world_from_surface.rotation.col(1) * cross_t;
  board.width = target.width;
  board.height = target.height;
  board.albedo = MakeTargetAlbedo(target);
  board.is_target = true;
  scene->AddRectangle(board);
  scene->Commit();
}

TEST(LaserModel, ChessboardSquaresDifferByTheConfiguredBias) {
  LaserConfig laser;
  SilenceLaser(&laser);
  TargetConfig target;  // chessboard
  Scene scene;
  TargetScene(target, 30 * kDegree, 0.4, &scene);
  const LaserScan scan = SimulateScan(scene, RigidTransform(), laser, 1, 0);
  int black = 0, white = 0;
  for (int beam = 0; beam < laser.beams; ++beam) {
    if (!scan.on_target[beam]) continue;
    const double angle = laser.angle_min + beam * laser.angle_increment;
    const Eigen::Vector3d direction(std::cos(angle), std::sin(angle), 0);
    const Hit hit = scene.Intersect(Eigen::Vector3d::Zero(), direction, 0, 100);
    ASSERT_TRUE(scan.valid[beam]);
    const double incidence = std::acos(std::abs(hit.normal.dot(direction)));
    const double error = scan.ranges[beam] - hit.distance;
    if (hit.albedo == target.albedo_black) {
      ++black;
      EXPECT_NEAR(error, RangeBias(laser, target.albedo_black, incidence, hit.distance), 1e-9);
      EXPECT_GT(error, 0.04);  // crenels of the paper's size: several cm at 2 m and 30 deg
    } else {
      ++white;
      EXPECT_NEAR(error, 0.0, 1e-9);
    }
  }
  EXPECT_GT(black, 10);
  EXPECT_GT(white, 10);
  // The defaults give the paper's 5.76 cm crenel at 2 m and 30 deg.
  EXPECT_NEAR(RangeBias(laser, target.albedo_black, 30 * kDegree, 2.0), 0.0576, 0.0005);
}

TEST(LaserModel, ModifiedTargetBandHasNoCrenels) {
  LaserConfig laser;
  SilenceLaser(&laser);
  TargetConfig target;
  target.pattern = "modified";
  Scene scene;
  TargetScene(target, 30 * kDegree, target.band_centre, &scene);
  const LaserScan scan = SimulateScan(scene, RigidTransform(), laser, 1, 0);
  int on_target = 0;
  for (int beam = 0; beam < laser.beams; ++beam) {
    if (!scan.on_target[beam]) continue;
    ++on_target;
    const double angle = laser.angle_min + beam * laser.angle_increment;
    const Hit hit = scene.Intersect(Eigen::Vector3d::Zero(),
                                    Eigen::Vector3d(std::cos(angle), std::sin(angle), 0), 0, 100);
    ASSERT_TRUE(scan.valid[beam]);
    EXPECT_DOUBLE_EQ(hit.albedo, target.albedo_white);
    EXPECT_NEAR(scan.ranges[beam], hit.distance, 1e-9);
  }
  EXPECT_GT(on_target, 20);
}

TEST(LaserModel, DarkSurfacesDropOutFromAbout30Degrees) {
  LaserConfig laser;
  EXPECT_LT(DropoutProbability(laser, laser.albedo_black, 15 * kDegree), 0.02);
  // The onset is where losses start: a tenth of the maximum there, half 2.2 widths on.
  EXPECT_NEAR(DropoutProbability(laser, laser.albedo_black, 30 * kDegree), laser.dropout_max / 10,
              1e-12);
  const double midpoint = 30 + laser.dropout_width_deg * std::log(9.0);
  EXPECT_NEAR(DropoutProbability(laser, laser.albedo_black, midpoint * kDegree),
              laser.dropout_max / 2, 1e-12);
  EXPECT_GT(DropoutProbability(laser, laser.albedo_black, 45 * kDegree), 0.7 * laser.dropout_max);
  EXPECT_EQ(DropoutProbability(laser, laser.albedo_white, 60 * kDegree), 0.0);
}

TEST(LaserModel, NoiseFollowsTheMeasuredUnitAndErrorReturnsAreInvalid) {
  LaserConfig laser;  // the real URG-04LX's: 3 mm to 1 m, 0.33 % beyond, at most 4.6 mm
  EXPECT_DOUBLE_EQ(RangeSigma(laser, 0.5), 0.003);
  EXPECT_DOUBLE_EQ(RangeSigma(laser, 1.25), 0.0033 * 1.25);
  EXPECT_DOUBLE_EQ(RangeSigma(laser, 3.0), 0.0046);
  LaserConfig datasheet = laser;  // experiments/sim/overlays/urg04lx_datasheet.yaml
  datasheet.noise_sigma_near = 0.005;
  datasheet.noise_fraction_far = 0.005;
  datasheet.noise_sigma_max = 0.0;
  EXPECT_DOUBLE_EQ(RangeSigma(datasheet, 0.5), 0.005);
  EXPECT_DOUBLE_EQ(RangeSigma(datasheet, 3.0), 0.015);
  // Nothing within range: every beam invalid.
  Scene scene;
  Rectangle far_wall;
  far_wall.world_from_surface.rotation << 0, 0, -1, -1, 0, 0, 0, 1, 0;
  far_wall.world_from_surface.translation = Eigen::Vector3d(8, 10, -2);
  far_wall.width = 20;
  far_wall.height = 4;
  scene.AddRectangle(far_wall);
  scene.Commit();
  const LaserScan scan = SimulateScan(scene, RigidTransform(), laser, 3, 0);
  for (std::uint8_t valid : scan.valid) EXPECT_EQ(valid, 0);
}

}  // namespace
}  // namespace lkcalib::sim

namespace lkcalib::sim {
namespace {

TEST(Furniture, TheLaserSeesATablesLegsButNotItsTop) {
  // The paper's Figure 8: a scan plane below the table top crosses only the legs.
  Scene scene;
  Furniture table;  // 1.2 x 0.8 m, 0.75 m high, 2 m ahead
  AddFurniture(table, /*floor_z=*/-0.30, /*index=*/0, &scene);
  scene.Commit();
  LaserConfig laser;
  SilenceLaser(&laser);
  laser.bias_black = 0.0;  // exact ranges: where the returns are is the point here
  const LaserScan scan = SimulateScan(scene, RigidTransform(), laser, 1, 0);
  int hits = 0;
  for (int beam = 0; beam < laser.beams; ++beam) {
    if (!scan.valid[beam]) continue;
    ++hits;
    const double angle = laser.angle_min + beam * laser.angle_increment;
    const Eigen::Vector2d p = scan.ranges[beam] * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    // Every return is on a leg: at the corners of the 0.8 x 1.2 m footprint.
    EXPECT_NEAR(std::abs(p.y()), 0.6 - 0.025, 0.03) << beam;
    EXPECT_GT(p.x(), 1.55);
  }
  EXPECT_GT(hits, 4);
  // A depth ray through the top sees it.
  const Hit top =
      scene.Intersect(Eigen::Vector3d(0, 0, 0.9), Eigen::Vector3d(1, 0, -0.2).normalized(), 0, 10);
  ASSERT_TRUE(top.valid);
  EXPECT_NEAR(top.point.z(), 0.45, 1e-6);  // the top's upper face: 0.75 m above the floor
}

}  // namespace
}  // namespace lkcalib::sim
