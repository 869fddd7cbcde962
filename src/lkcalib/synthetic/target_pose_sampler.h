// The one seeded sampler of target poses, for the Embree simulator and the analytic
// generator alike: m poses at 1-3 m, tilted within limits, each crossing the scan plane
// (through the band of a modified target) and wholly inside the depth camera's field of
// view, as a careful user would hold them. No Embree: the board and the camera are
// described by the few numbers the sampler needs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lkcalib/geometry/rigid_transform.h"
#include "lkcalib/sensor/pinhole_camera.h"

namespace lkcalib {

struct PoseSamplerConfig {
  double min_distance = 1.2, max_distance = 3.0;  // m, band centre from the laser
  double max_azimuth_deg = 15.0;                  // direction of the target from the laser
  double max_yaw_deg = 35.0;                      // turn about the vertical
  double max_pitch_deg = 25.0;                    // tilt about the board's horizontal axis
  double max_height_jitter = 0.03;                // m, band centre off the scan plane
  int max_attempts = 100000;
  bool Check(std::string* error) const;
};

// The board in its own coordinates: s right, t up, metres from its lower left corner.
struct BoardGeometry {
  double width = 0.8, height = 0.8;
  double band_bottom = 0.0, band_top = 0.8;  // where the scan line must cross (t)
  double anchor_t = 0.4;                     // the height placed on the scan plane
};

// The depth camera's pinhole and range, for "wholly inside the view".
struct DepthView : PinholeCamera {
  double min_range = 0.8, max_range = 4.0;
};

// world = laser frame (x forward, y left, z up); the floor at z = -laser_height.
struct RigPlacement {
  RigidTransform depth_from_laser;
  double laser_height = 0.45;
};

// world_from_target for each pose: target frame s right, t up, z towards the sensors.
// Throws InputError when max_attempts draws give too few poses.
std::vector<RigidTransform> SampleTargetPoses(int count, const PoseSamplerConfig& config,
                                              const BoardGeometry& target, const RigPlacement& rig,
                                              const DepthView& camera, std::uint64_t seed);

}  // namespace lkcalib
