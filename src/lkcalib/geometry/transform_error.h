// How far an estimated transform is from a reference one (the ground truth of simulated
// data): the geodesic rotation angle and the distance between the translations. The one
// definition every report, table and test uses.
#pragma once

#include "lkcalib/geometry/rigid_transform.h"

namespace lkcalib {

struct TransformError {
  double rotation_rad = 0.0;
  double translation_m = 0.0;
  double rotation_deg() const { return rotation_rad * 180.0 / 3.14159265358979323846; }
  double translation_mm() const { return 1e3 * translation_m; }
};

inline TransformError ErrorBetween(const RigidTransform& estimate, const RigidTransform& truth) {
  return {RotationAngleBetween(estimate.rotation, truth.rotation),
          (estimate.translation - truth.translation).norm()};
}

}  // namespace lkcalib
