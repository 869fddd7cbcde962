#include "sim/kinect_model.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>

#include "lkcalib/common/error.h"
#include "lkcalib/geometry/depth_correction.h"
#include "lkcalib/io/depth_unit_file.h"
#include "sim/sim_test_util.h"
#include "sim/simulation_config.h"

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

namespace lkcalib::sim {
namespace {

// A disparity distortion map used nowhere else: a smooth pattern of +-3 raw units with a
// slope across the image, unknown in one corner, with the real unit's decay (the toolbox's
// dc_alpha of its sample Kinect).
std::shared_ptr<DisparityDistortion> TestMap() {
  auto map = std::make_shared<DisparityDistortion>();
  map->width = 640;
  map->height = 480;
  map->alpha0 = 2.633635;
  map->alpha1 = 0.003853;
  map->beta.resize(640 * 480);
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u)
      map->beta[v * 640 + u] =
          u < 40 && v < 40 ? std::nanf("")
                           : static_cast<float>(2.0 * std::sin(u / 90.0) * std::cos(v / 70.0) +
                                                (u - 320) / 320.0);
  return map;
}

// The rendered wall's points, back-projected from its raw values through `unit` (with or
// without its map), rows [v0, v1] and columns [u0, u1].
std::vector<Eigen::Vector3d> WallPoints(const DepthFrame& frame, const DepthUnit& unit, int u0,
                                        int u1, int v0, int v1) {
  std::vector<Eigen::Vector3d> points;
  for (int v = v0; v <= v1; ++v)
    for (int u = u0; u <= u1; ++u) {
      const std::uint16_t raw = frame.raw_disparity[static_cast<size_t>(v) * frame.width + u];
      const double z = unit.Depth(u, v, raw);
      if (z <= 0.0) continue;
      points.emplace_back(z * (u - unit.camera.cx) / unit.camera.fx,
                          z * (v - unit.camera.cy) / unit.camera.fy, z);
    }
  return points;
}

TEST(KinectModel, DistortedRawIsTheInverseOfTheToolboxsCorrection) {
  const std::shared_ptr<DisparityDistortion> map = TestMap();
  for (const double raw : {450.0, 700.0, 950.0}) {
    const double d = DistortedRaw(*map, 400, 300, raw);
    EXPECT_NEAR(d + map->At(400, 300, d), raw, 1e-9);
    EXPECT_GT(std::abs(d - raw), 0.1);
    EXPECT_EQ(DistortedRaw(*map, 10, 10, raw), raw);  // unknown: no distortion
  }
}

// A wall at 1, 2 and 3 m seen by a unit with the map: read back through the map (the unit the
// toolbox would calibrate, sensor/depth_unit.h) the plane is the wall within the noise; read
// back without it, the mean depth bias along an 80 cm board's laser line at 2 m (row 240, the
// board centred) is what the map says to first order, c1 z^2 beta exp(alpha0 - alpha1 d).
TEST(KinectModel, AWallSeenThroughTheDistortionMapIsReadBackWithIt) {
  DepthCameraConfig camera;
  camera.distortion_map = TestMap();
  DepthIntrinsics nominal;
  nominal.raw_offset = camera.raw_offset;
  DepthUnit with_map = DepthUnitOf(nominal);
  with_map.distortion = *camera.distortion_map;
  const DepthUnit without_map = DepthUnitOf(nominal);
  for (const double z : {1.0, 2.0, 3.0}) {
    Scene scene;
    FrontoParallelScene(z, &scene);
    const DepthFrame frame = RenderDepthFrame(scene, RigidTransform(), camera, 7, 0, 1);
    const std::vector<Eigen::Vector3d> points = WallPoints(frame, with_map, 60, 600, 60, 440);
    ASSERT_GT(points.size(), 150000u);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : points) centroid += p;
    centroid /= static_cast<double>(points.size());
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& p : points) scatter += (p - centroid) * (p - centroid).transpose();
    const Eigen::Vector3d normal =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(0);
    const Plane plane = Plane{normal, normal.dot(centroid)}.Canonical();
    // The noise: 1.425e-3 z^2 a pixel, the lattice's step z^2 / (8 b f) half of it at most.
    const double step = z * z / (8 * camera.baseline * camera.fx);
    EXPECT_NEAR(plane.distance, z, 0.5 * step + 0.001) << z;
    EXPECT_LT(std::acos(std::min(1.0, plane.normal.z())), 0.1 * M_PI / 180) << z;
    if (z != 2.0) continue;
    // The laser line of an 80 cm board at 2 m: 0.8 m / 2 m x fx pixels about the centre.
    const int half = static_cast<int>(std::lround(0.4 / z * camera.fx));
    double measured = 0.0, predicted = 0.0;
    int count = 0;
    for (int v = 238; v <= 242; ++v)
      for (int u = 320 - half; u <= 320 + half; ++u) {
        const std::uint16_t raw = frame.raw_disparity[static_cast<size_t>(v) * frame.width + u];
        const double read = without_map.Depth(u, v, raw);
        if (read <= 0.0) continue;
        measured += read - z;
        const double d = without_map.RawOf(z);
        predicted += without_map.c1 * z * z * camera.distortion_map->At(u, v, d);
        ++count;
      }
    measured /= count;
    predicted /= count;
    std::cout << "2 m: mean bias along the line " << 1e3 * measured << " mm, from the map "
              << 1e3 * predicted << " mm\n";
    EXPECT_GT(std::abs(predicted), 0.002);  // the map moves this line by millimetres
    EXPECT_NEAR(measured, predicted, 0.1 * std::abs(predicted) + 0.0005);
  }
}

TEST(KinectModel, ADistortionMapOfAnotherSizeIsAConfigError) {
  DepthCameraConfig camera;
  auto map = TestMap();
  map->width = 320;
  camera.distortion_map = map;
  std::string error;
  EXPECT_FALSE(camera.Check(&error));
  EXPECT_NE(
      error.find("depth_camera.disparity_distortion: expected a map of the image's 640 x 480"),
      std::string::npos)
      << error;
}

}  // namespace
}  // namespace lkcalib::sim

namespace lkcalib::sim {
namespace {

// `depth_camera.disparity_distortion: FILE` (relative to the config) loads the unit's map; a
// unit without one is refused naming the field.
TEST(KinectModel, TheConfigNamesTheDistortionMapsUnitFile) {
  const std::string folder = FreshFolder("distortion_config");
  DepthIntrinsics nominal;
  nominal.raw_offset = 1090;
  DepthUnit unit = DepthUnitOf(nominal);
  unit.distortion = *TestMap();
  WriteDepthUnit(folder + "/unit.yaml", unit);
  WriteDepthUnit(folder + "/plain.yaml", DepthUnitOf(nominal));
  const auto config_with = [&](const std::string& file) {
    const std::string path = folder + "/sim_" + file;
    std::ofstream(path) << "format: lkcalib-sim/1\nbase: "
                        << SourcePath("experiments/sim/paper_chessboard.yaml")
                        << "\ndepth_camera:\n  disparity_distortion: " << file << "\n";
    return path;
  };
  const SimulationConfig config = ReadSimulationConfig(config_with("unit.yaml"));
  ASSERT_TRUE(config.depth_camera.distortion_map);
  EXPECT_EQ(config.depth_camera.distortion_map->beta.size(), 640u * 480u);
  EXPECT_TRUE(std::isnan(config.depth_camera.distortion_map->beta[0]));
  try {
    ReadSimulationConfig(config_with("plain.yaml"));
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("depth_camera.disparity_distortion"),
              std::string::npos)
        << error.what();
  }
  // Off by default.
  EXPECT_FALSE(ReadSimulationConfig(SourcePath("experiments/sim/paper_chessboard.yaml"))
                   .depth_camera.distortion_map);
}

}  // namespace
}  // namespace lkcalib::sim
