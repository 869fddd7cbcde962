// `lkcalib simulate`: a whole calibration capture from one config (experiments/sim/):
// the calibration scene (target, floor, walls), m sampled target poses, per pose a Kinect
// depth frame (and raw disparity), a laser scan, the target mask and a rough user ROI,
// written as an `lkcalib-dataset/2` folder with the ground truth; with a `color_camera`,
// its image (color/NNN.png), its intrinsics, the board's target.yaml and the ground
// truth's camera_from_depth and camera_from_laser too.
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
#include "sim/simulation_config.h"
#include "sim/targets.h"

namespace lkcalib::sim {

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
  // With config.color_camera: the colour camera's image (sim/color_camera.h).
  std::optional<ColorImage> color;
};

// The colour camera's pose in the world (the laser's frame at the capture's start).
RigidTransform WorldFromColorCamera(const SimulationConfig& config);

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
