// The calib tests' plane in another frame: n_b = R n_a, d_b = d_a + n_b . t for b = T a
// (calib/plane_registration.h's relation), canonical.
#pragma once

#include "lkcalib/geometry/plane.h"
#include "lkcalib/geometry/rigid_transform.h"

namespace lkcalib::testing {

inline Plane MapPlane(const RigidTransform& b_from_a, const Plane& in_a) {
  const Eigen::Vector3d n = b_from_a.rotation * in_a.normal;
  return Plane{n, in_a.distance + n.dot(b_from_a.translation)}.Canonical();
}

}  // namespace lkcalib::testing
