// `lkcalib simulate`: a whole calibration capture from one config (experiments/sim/):
// the calibration scene (target, floor, walls), m sampled target poses, per pose a Kinect
// depth frame (and raw disparity), a laser scan, the target mask and a rough user ROI,
// written as an `lkcalib-dataset/1` folder with the ground truth.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lkcalib/geometry/depth_correction.h"
#include "lkcalib/geometry/plane.h"
#include "lkcalib/sensor/depth_image.h"
#include "lkcalib/sensor/laser_scan.h"
#include "sim/kinect_model.h"
#include "sim/laser_model.h"
#include "sim/pose_sampler.h"
#include "sim/scene.h"
#include "sim/targets.h"

namespace lkcalib::sim {

// A piece of furniture for the fusion scenarios: a table the laser sees only by its legs
// (the paper's Figure 8), a chair, or a wall-like panel both sensors see (Figure 7).
// Position of its centre on the floor, world frame (x forward, y left), and its yaw;
// sizes in metres (a wall: `depth` is its thickness and it has no legs).
struct Furniture {
  std::string kind = "table";  // "table", "chair" or "wall"
  double x = 2.0, y = 0.0, yaw_deg = 0.0;
  double width = 1.2, depth = 0.8, height = 0.75;  // table top / chair seat size and height
  double leg = 0.05;                               // square leg section
  double albedo = 0.4;
};

struct SceneConfig {
  std::vector<Furniture> furniture;  // none in the calibration captures
  // The robot's height above the floor (m). When > 0, each pose's ground truth has the
  // obstacle ranges (TrueObstacleRanges) and Simulate writes obstacles/NNN.csv.
  double robot_height = 0.0;
  bool floor = true;
  double floor_albedo = 0.3;
  double back_wall_distance = 4.5;  // m ahead of the laser
  double side_wall_distance = 2.5;  // m left and right
  double wall_albedo = 0.6;
};

struct SimulationConfig {
  std::uint64_t seed = 1;
  int threads = 1;
  int poses = 16;
  bool write_raw_disparity = false;
  double roi_growth = 0.35;  // ROI: the target's box grown by this fraction each side
  RigPlacement rig;
  DepthCameraConfig depth_camera;
  LaserConfig laser;
  TargetConfig target;
  PoseSamplerConfig sampler;
  SceneConfig scene;
  // Every key as parsed, defaults filled in: the provenance an experiment records.
  YAML::Node resolved;
};

// "unit_fx 590 px, ..." when the simulated Kinect has its own calibration error; empty
// when it matches its nominal calibration.
std::string DescribeUnitError(const DepthCameraConfig& camera);
// The unit's error as rt-depth models it (geometry/depth_correction.h): scale unit_fx / fx
// (rt-depth has one scale for both axes; unit_fy is not used) and the disparity offset.
DepthCorrection TrueDepthCorrection(const DepthCameraConfig& camera);

// Reads and checks a simulation config (a `base: FILE` is loaded first and the file merged
// over it); InputError names the file and the field.
SimulationConfig ReadSimulationConfig(const std::string& path);
// The same from a YAML tree (e.g. a config with an experiment's overlay); `source` names
// it in errors.
SimulationConfig ParseSimulationConfig(const YAML::Node& root, const std::string& source);

// Writes the dataset into `folder` (created if needed): per pose SimulatePose, then the
// files of the dataset format.
void Simulate(const SimulationConfig& config, const std::string& folder);

// One pose of a capture in memory, exactly what Simulate writes for it: the depth frame
// (with the target mask, and the raw disparity when asked), the laser scan as the dataset
// records it, the true plane in the depth frame, the true beam interval and the ROI.
struct SimulatedPose {
  DepthFrame frame;
  LaserScanRecord scan;
  Plane plane_in_depth;
  std::array<int, 2> laser_beams{};
  std::optional<RegionOfInterest> roi;
  // When scene.robot_height > 0 (TrueObstacleRanges): per beam the true obstacle range
  // and the piece of furniture it is on (-1: the room, the target, or none).
  std::vector<std::optional<double>> obstacle_ranges;
  std::vector<int> obstacle_furniture;
};

// Per laser beam, the nearest obstacle between the floor and the robot's height: the
// scene ray-cast along the beam's direction by horizontal rays from the laser's vertical
// axis (world = laser frame, floor at floor_z) every centimetre of height from 1 cm above
// the floor to robot_height above it; the range is in the scan plane. nullopt when no
// ray hits anything; `furniture` receives the hit's piece of furniture (-1 otherwise).
std::vector<std::optional<double>> TrueObstacleRanges(const Scene& scene, const LaserConfig& laser,
                                                      double floor_z, double robot_height,
                                                      std::vector<int>* furniture);

// The capture's target poses (the sampler, seeded by config.seed).
std::vector<RigidTransform> SampleCaptureTargets(const SimulationConfig& config);

// Pose j of the capture (its noise streams are those of pose j); reuses pose's buffers.
// The ROI is the board's imaged box, grown by roi_growth. A `region` in outputs (any box)
// asks for the ROI's pixels only: what the in-memory extraction of a sweep reads.
void SimulatePose(const SimulationConfig& config, int j, const RigidTransform& world_from_target,
                  const DepthOutputs& outputs, SimulatedPose* pose);

// The intrinsics a simulated dataset's manifest records (the nominal ones, mm depth).
DepthIntrinsics DatasetIntrinsics(const DepthCameraConfig& camera);

// A table, chair or wall standing on the floor at z = floor_z; its surfaces are tagged
// with `index` (Rectangle::furniture).
void AddFurniture(const Furniture& piece, double floor_z, int index, Scene* scene);

// The calibration scene with the target at world_from_target.
void BuildCalibrationScene(const SimulationConfig& config, const RigidTransform& world_from_target,
                           Scene* scene);

}  // namespace lkcalib::sim
