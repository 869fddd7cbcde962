// The Cramer-Rao bound of the extrinsic: the Fisher information of the laser ranges about
// (rotation vector, translation) at the true rig, with the planes known or estimated from
// the depth camera's points (a nuisance marginalised by the Schur complement). Beside
// calib/observability.h, which asks the same question of the measured capture: what the
// poses can determine. The sweeps compare every solver's error with it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "lkcalib/correspondences/pose_observation.h"
#include "lkcalib/geometry/plane.h"
#include "lkcalib/geometry/rigid_transform.h"

namespace lkcalib {

// Two unit vectors b1, b2 spanning the tangent plane of the unit normal n, with
// (b1, b2, n) right-handed: the directions a plane's normal is perturbed along.
void TangentBasis(const Eigen::Vector3d& n, Eigen::Vector3d* b1, Eigen::Vector3d* b2);

// Fisher information of xi = (rotation vector, translation) of depth_from_laser =
// (Exp(w) R, t + dt) at `truth`, for the laser points of `observations` with Gaussian
// range noise along their rays (`range_sigmas`, metres, one a point in order) on the
// planes `true_planes` (one a pose), and per pose a plane information matrix (3x3: two
// normal directions tangent to n, then the distance) whose plane is a nuisance
// marginalised out; an empty `plane_information` means known planes.
//   A point at true range r along u: n . (R r u + t) = d, so r(xi) = (d - n.t) / (n.R u),
//   dr/dw = -((R r u) x n) / (n.R u), dr/dt = -n / (n.R u); the information is
//   sum J J^T / sigma^2 over the points (and the Schur complement over the planes).
Eigen::Matrix<double, 6, 6> FisherInformation(
    const std::vector<PoseObservation>& observations, const std::vector<Plane>& true_planes,
    const RigidTransform& truth, const std::vector<double>& range_sigmas,
    const std::vector<Eigen::Matrix3d>& plane_information);

// The traces of the inverse's rotation and translation blocks; false when singular.
bool CramerRaoTraces(const Eigen::Matrix<double, 6, 6>& information, double* rotation_trace,
                     double* translation_trace);

}  // namespace lkcalib
