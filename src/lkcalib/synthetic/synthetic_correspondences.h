// Exact plane-line correspondences of a simulated rig, with stated noise: square boards
// placed by the simulator's pose sampler (target_pose_sampler.h: 1-3 m, tilted, wholly in
// the depth view, crossed by the scan plane), laser points on the intersection of each
// board with the scan plane (the geometry of the paper's Eq. 4), then Gaussian range
// noise along each ray and Gaussian noise on the planes. Used by the tests, the
// benchmarks and `lkcalib generate` for datasets/examples/.
#pragma once

#include <cstdint>
#include <vector>

#include "lkcalib/correspondences/pose_observation.h"
#include "lkcalib/geometry/rigid_transform.h"

namespace lkcalib {

// The paper's robot (its Figure 5): the laser about 10 cm below the Kinect, both looking
// forward. Laser x forward, y left, z up; depth x right, y down, z forward.
RigidTransform PaperRigDepthFromLaser();

struct SyntheticOptions {
  int num_poses = 16;
  int points_per_pose = 80;
  double min_distance = 1.0;  // metres, target centre from the laser
  double max_distance = 3.0;
  double max_tilt_deg = 30.0;         // yaw and pitch of the board (sampler's limits)
  double max_azimuth_deg = 20.0;      // direction of the board from the laser
  double target_size = 0.8;           // square side, metres
  double range_noise = 0.0;           // laser range sigma along the ray, metres
  double normal_noise_deg = 0.0;      // plane normal sigma, degrees
  double distance_noise = 0.0;        // plane distance sigma, metres
  double rig_perturbation_deg = 3.0;  // random rotation applied to the paper's rig
  double rig_perturbation_m = 0.03;   // random offset applied to its translation
  // Poses whose plane is moved after the scan (the "bad poses" of a real capture):
  // the last `num_bad_poses` poses get their plane shifted by bad_pose_offset along n
  // and turned by bad_pose_rotation_deg.
  int num_bad_poses = 0;
  double bad_pose_offset = 0.10;
  double bad_pose_rotation_deg = 10.0;
  std::uint64_t seed = 1;
};

struct SyntheticScene {
  RigidTransform depth_from_laser;  // ground truth
  std::vector<PoseObservation> observations;
  std::vector<Plane> true_planes;  // before plane noise and bad-pose moves
};

SyntheticScene GenerateSyntheticCorrespondences(const SyntheticOptions& options);

}  // namespace lkcalib
