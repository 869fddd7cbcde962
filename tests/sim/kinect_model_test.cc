#include "sim/kinect_model.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <set>

#include "lkcalib/geometry/depth_correction.h"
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
  EXPECT_NEAR(expected_step, 0.0116, 0.001);  // docs/sensors.md: about 11 mm at 2 m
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

// A plane turned by `angle` about the camera's vertical axis, through (0, 0, z).
void TurnedPlaneScene(double z, double angle, Scene* scene) {
  Rectangle plane;
  plane.world_from_surface.rotation =
      Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
  plane.world_from_surface.translation =
      Eigen::Vector3d(0, 0, z) - plane.world_from_surface.rotation * Eigen::Vector3d(5, 5, 0);
  plane.width = 10;
  plane.height = 10;
  plane.is_target = true;
  scene->AddRectangle(plane);
  scene->Commit();
}

// Standard deviation of the depth error (m) in the central 81 x 81 pixels.
double CentralDepthSigma(const DepthFrame& frame, const DepthCameraConfig& camera, double z,
                         double angle) {
  const Eigen::Vector3d normal(std::sin(angle), 0, std::cos(angle));  // R_y(angle) z
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int v = 200; v <= 280; ++v) {
    for (int u = 275; u <= 355; ++u) {
      const std::uint16_t mm = frame.depth_mm[static_cast<size_t>(v) * frame.width + u];
      if (!mm) continue;
      const Eigen::Vector3d ray((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, 1);
      const double error = mm / 1000.0 - normal.z() * z / normal.dot(ray);
      sum += error;
      sum2 += error * error;
      ++n;
    }
  }
  const double mean = sum / n;
  return std::sqrt(sum2 / n - mean * mean);
}

TEST(KinectModel, EdgeJitterAddsNoDepthNoiseOnATiltedPlaneRayJitterDoes) {
  // Nguyen et al.: the axial noise does not grow with incidence up to 60 deg, so the
  // default lateral jitter ("edge") must not add depth noise on a smooth tilted surface;
  // simkinect's "ray" jitter adds about z tan(theta) sigma / f.
  const double z = 1.0, angle = 60.0 * 3.14159265358979323846 / 180.0;
  DepthCameraConfig camera;
  Scene tilted;
  TurnedPlaneScene(z, angle, &tilted);
  auto sigma = [&] {
    return CentralDepthSigma(RenderDepthFrame(tilted, RigidTransform(), camera, 3, 1, 1), camera, z,
                             angle);
  };
  const double sigma_edge = sigma();
  camera.lateral_jitter_mode = "ray";
  const double sigma_ray = sigma();
  camera.lateral_jitter_px = 0;
  const double sigma_without = sigma();
  camera.lateral_jitter_px = 0.8;
  EXPECT_NEAR(sigma_edge, sigma_without, 0.01 * sigma_without);
  const double added = z * std::tan(angle) * camera.lateral_jitter_px / camera.fx;  // 2.4 mm
  EXPECT_NEAR(sigma_ray, std::hypot(sigma_edge, added), 0.15 * sigma_ray);
}

TEST(KinectModel, EdgeJitterStillMovesDepthEdges) {
  // A board's vertical edge: with the jitter the column where the board starts varies
  // from row to row by about lateral_jitter_px; without it, it is one column.
  Scene scene;
  Rectangle board;  // x from 0 to 2 m at z = 1.5: its left edge is the image's centre
  board.world_from_surface.translation = Eigen::Vector3d(0.0, -1.0, 1.5);
  board.width = 2;
  board.height = 2;
  board.is_target = true;
  scene.AddRectangle(board);
  scene.Commit();
  DepthCameraConfig camera;
  auto edge_columns = [&](const DepthFrame& frame) {
    std::set<int> columns;
    for (int v = 100; v < 380; ++v) {
      for (int u = 0; u < frame.width; ++u) {
        if (frame.target_mask[static_cast<size_t>(v) * frame.width + u]) {
          columns.insert(u);
          break;
        }
      }
    }
    return columns;
  };
  EXPECT_GE(edge_columns(RenderDepthFrame(scene, RigidTransform(), camera, 5, 1, 1)).size(), 4u);
  camera.lateral_jitter_px = 0;
  EXPECT_EQ(edge_columns(RenderDepthFrame(scene, RigidTransform(), camera, 5, 1, 1)).size(), 1u);
}

TEST(KinectModel, UnknownJitterModeIsAConfigError) {
  DepthCameraConfig camera;
  camera.lateral_jitter_mode = "pixel";
  std::string error;
  EXPECT_FALSE(camera.Check(&error));
  EXPECT_NE(error.find("lateral_jitter_mode"), std::string::npos);
}

TEST(KinectModel, APlaneFittedToDepthOfAUnitWithItsOwnErrorIsCorrectedByTheClosedForm) {
  // A unit error used nowhere else in the repository: focal 583.4 px, offset 0.18 px. The
  // depth is rendered by that unit and back-projected with the nominal constants, as a
  // driver does; the plane fitted to it, corrected (geometry/depth_correction.h), is the
  // true one, to what the 1/8 px rounding leaves.
  DepthCameraConfig camera;
  camera.disparity_noise_px = 0.0;
  camera.lateral_jitter_px = 0.0;
  camera.unit_fx = camera.unit_fy = 583.4;
  camera.unit_disparity_offset_px = 0.18;
  const DepthCorrection unit{583.4 / camera.fx, 0.18};
  for (const auto& [z, angle] : {std::pair<double, double>{1.4, 0.5}, {2.6, -0.7}, {3.3, 0.2}}) {
    Scene scene;
    TurnedPlaneScene(z, angle, &scene);
    const DepthFrame frame = RenderDepthFrame(scene, RigidTransform(), camera, 1, 0, 1);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> points;
    for (int v = 0; v < frame.height; v += 2) {
      for (int u = 0; u < frame.width; u += 2) {
        const std::uint16_t mm = frame.depth_mm[static_cast<size_t>(v) * frame.width + u];
        if (!mm) continue;
        const double zm = mm / 1000.0;
        points.emplace_back(zm * (u - camera.cx) / camera.fx, zm * (v - camera.cy) / camera.fy, zm);
        centroid += points.back();
      }
    }
    ASSERT_GT(points.size(), 10000u);
    centroid /= static_cast<double>(points.size());
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& p : points) scatter += (p - centroid) * (p - centroid).transpose();
    const Eigen::Vector3d normal =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(0);
    const Plane measured = Plane{normal, normal.dot(centroid)}.Canonical();
    const Plane truth =
        Plane{Eigen::Vector3d(std::sin(angle), 0, std::cos(angle)), z * std::cos(angle)}
            .Canonical();
    const Plane corrected = CorrectPlane(measured, unit, camera.baseline * camera.fx);
    const double after = std::acos(std::min(1.0, corrected.normal.dot(truth.normal)));
    EXPECT_LT(after, 0.05 * 3.14159265358979323846 / 180) << "z " << z << " angle " << angle;
    EXPECT_NEAR(corrected.distance, truth.distance, 0.002) << "z " << z;
    // And the uncorrected plane is visibly off: the error is real, not a rounding.
    EXPECT_GT(std::abs(measured.distance - truth.distance), 0.01) << "z " << z;
  }
}

}  // namespace
}  // namespace lkcalib::sim

namespace lkcalib::sim {
namespace {

// A table top above the camera seen from below: its underside (y = -0.10, depth frame, y
// down) is at grazing incidence near its front edge (z = 2 m). A pixel whose own ray
// passes below the edge but whose jittered ray meets the underside must not be put on the
// underside's plane in front of the edge (free space): it shows the edge, at its depth.
TEST(KinectModel, EdgeJitterPutsNoPointInFrontOfAGrazingSurfacesEdge) {
  Scene scene;
  scene.AddBox(Eigen::Vector3d(-1.0, -0.13, 2.0), Eigen::Vector3d(1.0, -0.10, 2.8), 0.5, "top");
  Rectangle wall;  // behind, at z = 3.9 m
  wall.world_from_surface.translation = Eigen::Vector3d(-10, -10, 3.9);
  wall.width = 20;
  wall.height = 20;
  scene.AddRectangle(wall);
  scene.Commit();
  DepthCameraConfig camera;  // edge jitter, the anchored noise
  const DepthFrame frame = RenderDepthFrame(scene, RigidTransform(), camera, 11, 1, 1);
  int on_top = 0;
  double nearest = 10.0;
  for (std::uint16_t mm : frame.depth_mm) {
    if (mm == 0 || mm > 3500) continue;  // no depth, or the wall
    ++on_top;
    nearest = std::min(nearest, mm / 1000.0);
  }
  ASSERT_GT(on_top, 1000);
  // Quantisation at 2 m is 1.1 cm a step, the noise well under a step: 3 cm is plenty.
  EXPECT_GT(nearest, 2.0 - 0.03);
}

}  // namespace
}  // namespace lkcalib::sim
