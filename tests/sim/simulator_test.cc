// The simulator end to end on the shipped paper configs: what issue "Simulator" asks a
// new user to find in the datasets.
#include "sim/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/io/dataset.h"
#include "sim/sim_test_util.h"
#include "testing/files.h"

namespace lkcalib::sim {
namespace {

using lkcalib::testing::Slurp;

// RMS distance of the valid laser points on the target from the true target line (the
// true plane mapped to the laser frame), over every pose.
double LaserResidualRms(const Dataset& dataset) {
  double sum = 0.0;
  int count = 0;
  const RigidTransform laser_from_depth = dataset.depth_from_laser->Inverse();
  for (const DatasetPose& pose : dataset.poses) {
    const LaserScanRecord scan =
        ReadLaserCsv(dataset.Path(pose.File("laser")), dataset.Laser().laser);
    const Plane& plane = pose.ground_truth->plane_in_depth;
    const Eigen::Vector3d normal_in_laser = laser_from_depth.rotation * plane.normal;
    const double distance_in_laser =
        plane.distance + normal_in_laser.dot(laser_from_depth.translation);
    // Margin of 2 beams off each end keeps the mixed pixels at the edges out.
    for (int beam = pose.ground_truth->laser_beams[0] + 2;
         beam <= pose.ground_truth->laser_beams[1] - 2; ++beam) {
      if (!scan.ranges[beam]) continue;
      const Eigen::Vector3d p(*scan.ranges[beam] * std::cos(scan.angles[beam]),
                              *scan.ranges[beam] * std::sin(scan.angles[beam]), 0.0);
      const double residual = normal_in_laser.dot(p) - distance_in_laser;
      sum += residual * residual;
      ++count;
    }
  }
  return std::sqrt(sum / count);
}

class PaperSimulation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    chessboard_ = FreshFolder("paper_chessboard");
    modified_ = FreshFolder("paper_modified");
    Simulate(ReadSimulationConfig(SourcePath("experiments/sim/paper_chessboard.yaml")),
             chessboard_);
    Simulate(ReadSimulationConfig(SourcePath("experiments/sim/paper_modified.yaml")), modified_);
  }
  static std::string chessboard_, modified_;
};
std::string PaperSimulation::chessboard_, PaperSimulation::modified_;

TEST_F(PaperSimulation, EveryDepthLiesOnTheQuantisationLattice) {
  for (const std::string& folder : {chessboard_, modified_}) {
    const Dataset dataset = ReadDataset(folder);
    ASSERT_EQ(dataset.poses.size(), 16u);
    const double bf8 = 8 * dataset.Depth().depth.baseline * dataset.Depth().depth.fx;
    for (const DatasetPose& pose : dataset.poses) {
      const DepthImage depth =
          ReadDepthPng(dataset.Path(pose.File("depth")), dataset.Depth().depth);
      int valid = 0;
      for (std::uint16_t mm : depth.values) {
        if (mm == 0) continue;
        ++valid;
        const double k = std::round(bf8 / (mm / 1000.0));
        ASSERT_LE(std::abs(1000 * bf8 / k - mm), 0.5) << folder << " pose " << pose.id << " " << mm;
        ASSERT_GE(mm, 800);
        ASSERT_LE(mm, 4000);
      }
      EXPECT_GT(valid, 20000) << pose.id;
    }
  }
}

TEST_F(PaperSimulation, GroundTruthPlanesReproduceTheRenderedTarget) {
  for (const std::string& folder : {chessboard_, modified_}) {
    const Dataset dataset = ReadDataset(folder);
    const DepthIntrinsics& k = dataset.Depth().depth;
    for (const DatasetPose& pose : dataset.poses) {
      const DepthImage depth = ReadDepthPng(dataset.Path(pose.File("depth")), k);
      const std::vector<std::uint8_t> mask =
          ReadPng8(dataset.Path(pose.ground_truth->mask), k.width, k.height);
      double sum = 0.0, sum_squares = 0.0;
      int count = 0;
      for (int v = 0; v < k.height; ++v) {
        for (int u = 0; u < k.width; ++u) {
          const size_t i = static_cast<size_t>(v) * k.width + u;
          if (!mask[i] || depth.values[i] == 0) continue;
          const double z = depth.values[i] * k.depth_scale;
          const Eigen::Vector3d p(z * (u - k.cx) / k.fx, z * (v - k.cy) / k.fy, z);
          const double residual = pose.ground_truth->plane_in_depth.SignedDistance(p);
          sum += residual;
          sum_squares += residual * residual;
          ++count;
        }
      }
      ASSERT_GT(count, 5000) << pose.id;
      const double mean = sum / count, rms = std::sqrt(sum_squares / count);
      // Within the noise: quantisation steps of 3-25 mm at 1.2-3.5 m, 1/6 px disparity
      // noise and 0.5 px jitter (which smear the target's edges onto the background).
      EXPECT_LT(std::abs(mean), 0.01) << folder << " pose " << pose.id;
      EXPECT_LT(rms, 0.06) << folder << " pose " << pose.id;
    }
  }
}

TEST_F(PaperSimulation, ChessboardLaserResidualsAtLeastThreeTimesTheModifiedTargets) {
  const double chessboard = LaserResidualRms(ReadDataset(chessboard_));
  const double modified = LaserResidualRms(ReadDataset(modified_));
  EXPECT_GT(chessboard, 3.0 * modified) << "chessboard " << chessboard << " modified " << modified;
  std::cout << "laser residual rms about the true line: chessboard " << chessboard
            << " m, modified " << modified << " m, ratio " << chessboard / modified << "\n";
}

TEST_F(PaperSimulation, EveryPoseCrossesTheScanPlaneOnTheTarget) {
  for (const std::string& folder : {chessboard_, modified_}) {
    const Dataset dataset = ReadDataset(folder);
    for (const DatasetPose& pose : dataset.poses) {
      const auto& beams = pose.ground_truth->laser_beams;
      EXPECT_GT(beams[1] - beams[0], 20) << pose.id;  // 80 cm at 3 m is ~ 43 beams
      ASSERT_TRUE(pose.roi.has_value());
    }
  }
}

TEST(Simulate, SameConfigAndSeedGiveIdenticalFilesOnOneOrTwoThreads) {
  SimulationConfig config =
      ReadSimulationConfig(SourcePath("experiments/sim/paper_chessboard.yaml"));
  config.poses = 3;
  const std::string one = FreshFolder("threads1"), two = FreshFolder("threads2");
  config.threads = 1;
  Simulate(config, one);
  config.threads = 2;
  Simulate(config, two);
  for (const char* file : {"dataset.yaml", "depth/000.png", "depth/002.png", "depth/001_raw.png",
                           "laser/000.csv", "laser/002.csv", "masks/001.png"}) {
    const std::string a = Slurp(one + "/" + file);
    ASSERT_FALSE(a.empty()) << file;
    EXPECT_EQ(a, Slurp(two + "/" + file)) << file;
  }
}

TEST(ReadSimulationConfig, UnknownKeysAndBadValuesNameTheField) {
  const std::string folder = FreshFolder("bad_config");
  auto error_of = [&](const std::string& text) {
    const std::string path = folder + "/c.yaml";
    std::ofstream(path) << text;
    try {
      ReadSimulationConfig(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of("format: lkcalib-sim/1\nlaser: {bais_black: 0.1}\n")
                .find("laser.bais_black: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of("format: lkcalib-sim/1\ntarget: {pattern: stripes}\n").find("target.pattern"),
            std::string::npos);
  EXPECT_NE(error_of("format: lkcalib-sim/1\ndepth_camera: {fx: .nan}\n")
                .find("depth_camera.fx: expected a finite number"),
            std::string::npos);
  EXPECT_NE(error_of("format: other/1\n").find("format: expected 'lkcalib-sim/1'"),
            std::string::npos);
  EXPECT_NE(error_of("format: lkcalib-sim/1\nposes: 0\n").find("poses: expected 1..1000"),
            std::string::npos);
  // A board with more tags or markers than its dictionary has codes (6 x 6 tags of
  // tag16h5's 30; 10 x 10 squares, 50 markers, of DICT_4X4_50's 50 fit, 12 x 12 do not).
  EXPECT_NE(error_of("format: lkcalib-sim/1\ntarget: {pattern: aprilgrid, width: 0.8, height: "
                     "0.8, square: 0.1, tag_spacing: 0.3, dictionary: tag16h5}\n")
                .find("target.dictionary: tag16h5 has 30 tags, the grid needs 36"),
            std::string::npos);
  EXPECT_EQ(error_of("format: lkcalib-sim/1\ntarget: {pattern: aprilgrid, width: 0.8, height: "
                     "0.8, square: 0.1, tag_spacing: 0.3, dictionary: tag36h11}\n"),
            "");
  EXPECT_NE(error_of("format: lkcalib-sim/1\ntarget: {pattern: charuco, width: 0.96, height: "
                     "0.96, square: 0.08, dictionary: DICT_4X4_50}\n")
                .find("target.dictionary: DICT_4X4_50 has 50 markers, the board needs 72"),
            std::string::npos);
}

}  // namespace
}  // namespace lkcalib::sim

namespace lkcalib::sim {
namespace {

TEST(ReadSimulationConfig, FusionScenariosHaveTheirFurniture) {
  const SimulationConfig table = ReadSimulationConfig(SourcePath("experiments/fusion/table.yaml"));
  ASSERT_EQ(table.scene.furniture.size(), 1u);
  EXPECT_EQ(table.scene.furniture[0].kind, "table");
  EXPECT_DOUBLE_EQ(table.scene.robot_height, 1.0);
  EXPECT_DOUBLE_EQ(table.depth_camera.fx, 575.8157);  // the paper rig, through `base`
  const SimulationConfig chair = ReadSimulationConfig(SourcePath("experiments/fusion/chair.yaml"));
  ASSERT_EQ(chair.scene.furniture.size(), 1u);
  EXPECT_DOUBLE_EQ(chair.scene.furniture[0].width, 0.45);  // the chair's defaults
  EXPECT_DOUBLE_EQ(chair.scene.furniture[0].height, 0.40);
  const SimulationConfig wall = ReadSimulationConfig(SourcePath("experiments/fusion/wall.yaml"));
  EXPECT_EQ(wall.scene.furniture[0].kind, "wall");
}

}  // namespace
}  // namespace lkcalib::sim

namespace lkcalib::sim {
namespace {

// The true obstacle ranges against the scene's geometry worked by hand: a table straight
// ahead, its top's front face at x = 2 - 0.4 (the laser passes under the top at 0.75 m
// but the 1 cm ray fan up to the robot's height meets it), a panel to the left, nothing
// behind the laser.
TEST(TrueObstacleRanges, AreTheNearestFurnitureUpToTheRobotsHeight) {
  SimulationConfig config;
  config.rig.laser_height = 0.45;
  config.scene.robot_height = 1.0;
  Furniture table;
  table.x = 2.0;
  table.y = 0.0;
  table.width = 1.2;
  table.depth = 0.8;
  table.height = 0.75;
  Furniture panel;
  panel.kind = "wall";
  panel.x = 0.0;
  panel.y = 1.5;
  panel.yaw_deg = 90;  // its thickness along y: the face at y = 1.5 - 0.025
  panel.width = 1.0;
  panel.depth = 0.05;
  panel.height = 1.2;
  config.scene.furniture = {table, panel};
  config.scene.back_wall_distance = 4.5;
  RigidTransform far_target;
  far_target.translation = Eigen::Vector3d(4.0, 3.0, 0.0);  // out of the way
  Scene scene;
  BuildCalibrationScene(config, far_target, &scene);
  std::vector<int> furniture;
  const std::vector<std::optional<double>> ranges = TrueObstacleRanges(
      scene, config.laser, -config.rig.laser_height, config.scene.robot_height, &furniture);
  ASSERT_EQ(ranges.size(), static_cast<size_t>(config.laser.beams));
  auto beam_at = [&](double angle) {
    return static_cast<int>(
        std::lround((angle - config.laser.angle_min) / config.laser.angle_increment));
  };
  const int ahead = beam_at(0.0);
  const double angle_ahead = config.laser.angle_min + ahead * config.laser.angle_increment;
  ASSERT_TRUE(ranges[ahead]);
  EXPECT_NEAR(*ranges[ahead], 1.6 / std::cos(angle_ahead), 1e-5);  // float rays, 1e-5 m
  EXPECT_EQ(furniture[ahead], 0);
  const int left = beam_at(M_PI / 2);
  const double angle_left = config.laser.angle_min + left * config.laser.angle_increment;
  ASSERT_TRUE(ranges[left]);
  EXPECT_NEAR(*ranges[left], 1.475 / std::sin(angle_left), 1e-5);
  EXPECT_EQ(furniture[left], 1);
  // 110 deg: past the panel's end (x = -0.5), the side wall at y = 2.5, which starts 1 m
  // behind the laser (the room: not furniture).
  const int side = beam_at(110.0 * M_PI / 180.0);
  const double angle_side = config.laser.angle_min + side * config.laser.angle_increment;
  ASSERT_TRUE(ranges[side]);
  EXPECT_NEAR(*ranges[side], 2.5 / std::sin(angle_side), 1e-5);
  EXPECT_EQ(furniture[side], -1);
  // The last beams (~119.5 deg) pass behind the side walls' start: nothing.
  EXPECT_FALSE(ranges.front());
  EXPECT_FALSE(ranges.back());

  // Without the furniture's top in reach (a robot 70 cm high) the table is its legs.
  std::vector<int> low_furniture;
  const std::vector<std::optional<double>> low =
      TrueObstacleRanges(scene, config.laser, -0.45, 0.70, &low_furniture);
  EXPECT_GT(*low[ahead], 1.7);  // between the front legs: the back wall or the target
  EXPECT_NE(low_furniture[ahead], 0);
}

TEST(Simulate, WritesTheObstacleRangesOfAFusionScenario) {
  SimulationConfig config = ReadSimulationConfig(SourcePath("experiments/fusion/table.yaml"));
  config.poses = 1;
  const std::string folder = FreshFolder("obstacles");
  Simulate(config, folder);
  const Dataset dataset = ReadDataset(folder);
  ASSERT_EQ(dataset.poses.size(), 1u);
  const PoseGroundTruth& truth = *dataset.poses[0].ground_truth;
  EXPECT_EQ(truth.obstacle_ranges, "obstacles/000.csv");
  const LaserScanRecord obstacles =
      ReadLaserCsv(dataset.Path(truth.obstacle_ranges), dataset.Laser().laser);
  SimulatedPose pose;
  SimulatePose(config, 0, SampleCaptureTargets(config)[0], DepthOutputs{}, &pose);
  ASSERT_EQ(obstacles.ranges.size(), pose.obstacle_ranges.size());
  int on_table = 0;
  for (size_t i = 0; i < obstacles.ranges.size(); ++i) {
    EXPECT_EQ(obstacles.ranges[i], pose.obstacle_ranges[i]) << "beam " << i;  // round trip
    on_table += pose.obstacle_furniture[i] == 0;
  }
  EXPECT_GT(on_table, 100);  // the table spans ~44 deg: ~125 beams
  EXPECT_EQ(Slurp(dataset.Path(truth.obstacle_ranges)).substr(0, 18), "index,angle,range\n");
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace lkcalib::sim
