// Seeded sampler of target poses for a calibration capture: m poses at 1-3 m, tilted
// within limits, each crossing the scan plane (through the band of a modified target)
// and wholly inside the depth camera's field of view, as a careful user would hold them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/kinect_model.h"
#include "sim/synthetic/synthetic_correspondences.h"
#include "sim/targets.h"

namespace lkcalib::sim {

struct PoseSamplerConfig {
  double min_distance = 1.2, max_distance = 3.0;  // m, band centre from the laser
  double max_azimuth_deg = 15.0;                  // direction of the target from the laser
  double max_yaw_deg = 35.0;                      // turn about the vertical
  double max_pitch_deg = 25.0;                    // tilt about the board's horizontal axis
  double max_height_jitter = 0.03;                // m, band centre off the scan plane
  int max_attempts = 100000;
  bool Check(std::string* error) const;
};

// world_from_target for each pose: target frame s right, t up (board coordinates of
// targets.h), z towards the sensors.
struct RigPlacement {
  RigidTransform depth_from_laser = PaperRigDepthFromLaser();
  double laser_height = 0.45;  // m above the floor; world = laser frame, floor z = -height
};

std::vector<RigidTransform> SampleTargetPoses(int count, const PoseSamplerConfig& config,
                                              const TargetConfig& target, const RigPlacement& rig,
                                              const DepthCameraConfig& camera, std::uint64_t seed);

}  // namespace lkcalib::sim
