// One observation per target pose, the data every later stage shares: the target's plane
// in the camera's frame (the depth camera's, or a colour camera's: the correspondence
// set names which, io/correspondences.h) and the laser points on the target (the n points
// p~_L of Eq. 4).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "lkcalib/geometry/plane.h"

namespace lkcalib {

struct PoseObservation {
  int id = 0;
  Plane plane_in_camera;                         // n . p_camera = d, d >= 0
  std::vector<Eigen::Vector2d> points_in_laser;  // on the scan plane z = 0, metres
  // Of (nx, ny, nz, d), when the plane's extraction gave one (a board's pose in a colour
  // image, vision/board_pose.h); rt's covariance then counts the plane's error too.
  std::optional<Eigen::Matrix4d> plane_covariance;
};

// Total number of laser points over the observations.
inline int CountPoints(const std::vector<PoseObservation>& observations) {
  int count = 0;
  for (const PoseObservation& observation : observations) {
    count += static_cast<int>(observation.points_in_laser.size());
  }
  return count;
}

// The observations whose ids are listed, in the order of `observations`.
std::vector<PoseObservation> SelectPoses(const std::vector<PoseObservation>& observations,
                                         const std::vector<int>& ids);

}  // namespace lkcalib
