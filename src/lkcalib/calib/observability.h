// Checks that a set of poses determines the full 6-DoF depth_from_laser before any
// solver runs (docs/sensors.md, "Degeneracies"): normals all nearly parallel leave the
// translation in the target plane and the rotation about n unobservable; normals that
// do not span 3-D (all perpendicular to some direction a) leave the translation along a
// (and the tilts that move the scan plane along a) unobservable. Refused input throws
// InputError with a message naming the unobservable directions in the depth frame.
#pragma once

#include <string>
#include <vector>

#include "lkcalib/calib/solver.h"

namespace lkcalib {

struct ObservabilityOptions {
  // Poses are refused when the rms out-of-span component of their normals is below
  // sin(min_normal_spread_deg): about the tilt a careful user gets with a hand-held
  // target is 10-30 degrees; 2.5 degrees is well inside the noise-only regime.
  double min_normal_spread_deg = 2.5;
  // A laser segment shorter than this (metres) gives no direction.
  double min_segment_length = 0.01;
  std::string source;  // file name, for the message
};

struct ObservabilityReport {
  Eigen::Vector3d normal_singular_values = Eigen::Vector3d::Zero();  // of [n_j^T] / sqrt(m)
  Eigen::Matrix3d normal_directions = Eigen::Matrix3d::Identity();   // right singular vectors
};

// Throws InputError when the poses cannot determine depth_from_laser.
ObservabilityReport CheckObservability(const std::vector<PoseObservation>& observations,
                                       const ObservabilityOptions& options);

}  // namespace lkcalib
