// Reprojection errors of a calibration, per laser point, in the paper's two metrics:
// orthogonal (Eq. 3: n . (R p + t) - d) and beam (Dupont et al., cost_functions/beam.h),
// and the per-pose RMS. These are the samples behind Table 1 and the Kruskal-Wallis tests.
#pragma once

#include <vector>

#include "lkcalib/correspondences/pose_observation.h"
#include "lkcalib/geometry/rigid_transform.h"

namespace lkcalib {

struct PointError {
  int pose_id = 0;
  int point_index = 0;
  double orthogonal = 0.0;  // signed, metres
  double beam = 0.0;        // signed, metres; infinite when the ray is parallel to the plane
};

std::vector<PointError> ComputePointErrors(const std::vector<PoseObservation>& observations,
                                           const RigidTransform& depth_from_laser);

struct PoseRms {
  int pose_id = 0;
  double orthogonal = 0.0;
  double beam = 0.0;
};

std::vector<PoseRms> ComputePoseRms(const std::vector<PoseObservation>& observations,
                                    const RigidTransform& depth_from_laser);

// RMS over all the points of the observations, in each metric.
PoseRms ComputeOverallRms(const std::vector<PoseObservation>& observations,
                          const RigidTransform& depth_from_laser);

}  // namespace lkcalib
