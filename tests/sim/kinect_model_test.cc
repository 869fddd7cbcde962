#include "sim/kinect_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/sim_test_util.h"

namespace lkcalib::sim {
namespace {

// A large plane facing the camera at depth z (depth frame = world here).
void FrontoParallelScene(double z, Scene* scene) {
  Rectangle wall;
  wall.world_from_surface.translation = Eigen::Vector3d(-10, -10, z);
  wall.width = 20;
  wall.height = 20;
  wall.uniform_albedo = 0.5;
  wall.is_target = true;
  scene->AddRectangle(wall);
  scene->Commit();
}

TEST(KinectModel, FrontoParallelPlaneRendersToTheQuantisedDepthExactly) {
  DepthCameraConfig camera;
  camera.disparity_noise_px = 0.0;
  camera.lateral_jitter_px = 0.0;
  for (double z : {0.93, 1.5, 2.0, 3.71}) {
    Scene scene;
    FrontoParallelScene(z, &scene);
    const DepthFrame frame = RenderDepthFrame(scene, RigidTransform(), camera, 1, 0, 1);
    int k = 0;
    const double expected = QuantisedDepth(z, 0.0, camera, &k);
    ASSERT_GT(expected, 0.0);
    const auto expected_mm = static_cast<std::uint16_t>(std::lround(expected * 1000));
    for (size_t i = 0; i < frame.depth_mm.size(); ++i) {
      ASSERT_EQ(frame.depth_mm[i], expected_mm) << "z " << z << " pixel " << i;
      ASSERT_EQ(frame.raw_disparity[i], camera.raw_offset - k);
      ASSERT_EQ(frame.target_mask[i], 255);
    }
  }
}

TEST(KinectModel, DepthStepNear2mIsZSquaredOver8bf) {
  const DepthCameraConfig camera;
  int k = 0;
  const double z = QuantisedDepth(2.0, 0.0, camera, &k);
  const double bf = camera.baseline * camera.fx;
  const double next = 8 * bf / (k - 1);  // the next level further away
  const double expected_step = z * z / (8 * bf);
  EXPECT_NEAR((next - z) / expected_step, 1.0, 0.05);
  EXPECT_NEAR(expected_step, 0.0116, 0.001);  // anchors.md: about 11 mm at 2 m
}

TEST(KinectModel, OutOfRangeIsInvalid) {
  DepthCameraConfig camera;
  int k = 0;
  EXPECT_EQ(QuantisedDepth(0.5, 0.0, camera, &k), 0.0);
  EXPECT_EQ(QuantisedDepth(4.5, 0.0, camera, &k), 0.0);
  Scene scene;
  FrontoParallelScene(5.0, &scene);
  const DepthFrame frame = RenderDepthFrame(scene, RigidTransform(), camera, 1, 0, 1);
  for (std::uint16_t value : frame.depth_mm) ASSERT_EQ(value, 0);
  for (std::uint16_t value : frame.raw_disparity) ASSERT_EQ(value, 2047);
}

TEST(KinectModel, NoisyDepthStaysOnTheLatticeAndIsThreadIndependent) {
  DepthCameraConfig camera;
  camera.nguyen_axial_noise = true;
  Scene scene;
  Rectangle slanted;
  slanted.world_from_surface.rotation =
      Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitY()).toRotationMatrix();
  slanted.world_from_surface.translation =
      Eigen::Vector3d(0, 0, 1.5) - slanted.world_from_surface.rotation * Eigen::Vector3d(3, 3, 0);
  slanted.width = 6;
  slanted.height = 6;
  scene.AddRectangle(slanted);
  scene.Commit();
  const DepthFrame one = RenderDepthFrame(scene, RigidTransform(), camera, 7, 3, 1);
  const DepthFrame two = RenderDepthFrame(scene, RigidTransform(), camera, 7, 3, 2);
  EXPECT_EQ(one.depth_mm, two.depth_mm);
  const double bf8 = 8 * camera.baseline * camera.fx;
  int valid = 0;
  for (std::uint16_t mm : one.depth_mm) {
    if (mm == 0) continue;
    ++valid;
    const double k = std::round(bf8 / (mm / 1000.0));
    ASSERT_LE(std::abs(1000 * bf8 / k - mm), 0.5) << mm;
  }
  EXPECT_GT(valid, 100000);
  const DepthFrame other_seed = RenderDepthFrame(scene, RigidTransform(), camera, 8, 3, 1);
  EXPECT_NE(one.depth_mm, other_seed.depth_mm);
}

}  // namespace
}  // namespace lkcalib::sim
