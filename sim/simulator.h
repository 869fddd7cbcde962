// `lkcalib simulate`: a whole calibration capture from one config (experiments/sim/):
// the calibration scene (target, floor, walls), m sampled target poses, per pose a Kinect
// depth frame (and raw disparity), a laser scan, the target mask and a rough user ROI,
// written as an `lkcalib-dataset/1` folder with the ground truth.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

#include "sim/kinect_model.h"
#include "sim/laser_model.h"
#include "sim/pose_sampler.h"
#include "sim/targets.h"

namespace lkcalib::sim {

struct SceneConfig {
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
};

// Reads and checks a simulation config; InputError names the file and the field.
SimulationConfig ReadSimulationConfig(const std::string& path);
// The same from a YAML tree (e.g. a config with an experiment's overlay); `source` names
// it in errors.
SimulationConfig ParseSimulationConfig(const YAML::Node& root, const std::string& source);

// Writes the dataset into `folder` (created if needed).
void Simulate(const SimulationConfig& config, const std::string& folder);

// The calibration scene with the target at world_from_target.
void BuildCalibrationScene(const SimulationConfig& config, const RigidTransform& world_from_target,
                           Scene* scene);

}  // namespace lkcalib::sim
