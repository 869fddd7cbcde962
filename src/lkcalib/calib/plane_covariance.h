// What the planes' own errors add to an extrinsic's covariance, when the observations carry
// them (PoseObservation::plane_covariance: a colour camera's board planes from PnP). For a
// least-squares solution theta = (w, t) of the laser residuals r_i = n . (R p_i + t) - d,
// weighted by `weight` (1 for rt, 1 / s^2 in the prior solver), with H its normal matrix,
// a plane error dP moves theta by -H^-1 weight J^T B dP (B = dr/dP, rows [(R p + t)^T, -1]),
// so a pose adds H^-1 (weight J_j^T B_j) C_j (weight J_j^T B_j)^T H^-1 (first order,
// the planes independent). Rotations as the left perturbation in the parent's frame.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "lkcalib/correspondences/pose_observation.h"
#include "lkcalib/geometry/rigid_transform.h"

namespace lkcalib {

// One laser point's residual r = n . (R p + t) - d at x, its row in (w, t), (R p) x n and
// n, and its row in the plane (n, d), [(R p + t)^T, -1].
struct LaserResidual {
  double r = 0.0;
  Eigen::Matrix<double, 6, 1> j;
  Eigen::Matrix<double, 1, 4> b;
};
LaserResidual LaserResidualAt(const PoseObservation& pose, const Eigen::Vector2d& point,
                              const RigidTransform& x);

// Whether any observation carries a plane covariance.
bool HasPlaneCovariance(const std::vector<PoseObservation>& observations);

// J^T J of the laser residuals at x (unweighted).
Eigen::Matrix<double, 6, 6> LaserInformation(const std::vector<PoseObservation>& observations,
                                             const RigidTransform& x);

// The sum above; zero when no observation has a plane covariance.
Eigen::Matrix<double, 6, 6> PlaneErrorCovariance(const std::vector<PoseObservation>& observations,
                                                 const RigidTransform& x,
                                                 const Eigen::Matrix<double, 6, 6>& h_inverse,
                                                 double weight);

}  // namespace lkcalib
