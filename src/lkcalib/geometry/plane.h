// A plane (n, d) with |n| = 1 and n·p = d, d >= 0 (docs/design.md conventions); the
// target plane of the paper's Eq. (3), expressed in the frame its name says.
#pragma once

#include <Eigen/Core>

namespace lkcalib {

struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double distance = 0.0;

  // Signed distance of a point from the plane (positive on the side n points to).
  double SignedDistance(const Eigen::Vector3d& point) const { return normal.dot(point) - distance; }

  // Returns the same plane with d >= 0 (flips n when d < 0) and |n| = 1.
  Plane Canonical() const {
    Plane plane;
    const double norm = normal.norm();
    plane.normal = normal / norm;
    plane.distance = distance / norm;
    if (plane.distance < 0.0) {
      plane.normal = -plane.normal;
      plane.distance = -plane.distance;
    }
    return plane;
  }
};

}  // namespace lkcalib
