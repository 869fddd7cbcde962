// The joint estimate of calib/rig.h: depth_from_laser and camera_from_depth from the three
// blocks at once, each measurement used once. A pose seen by both cameras has its board's
// plane pi_j (in the depth frame) as a nuisance unknown, and three measurements of it:
//   the laser points on it          n_j . (R_dl p + t_dl) - d_j,                 sigma s_A
//   the depth plane                 (n_j - n_d, d_j - d_d),                       its stated
//                                   covariance (calib/rig.h gives it the pairs' share)
//   the colour plane                (R_cd n_j - n_c, d_j + (R_cd n_j) . t_cd - d_c), the
//                                   colour plane's stated covariance (PnP)
// so that the laser's noise, shared by the laser-depth and laser-colour residuals of one
// scan, is not counted twice (Triggs et al., "Bundle Adjustment - A Modern Synthesis",
// 2000: the planes play the points' part). A pose seen by the depth camera alone gives its
// laser residuals on its measured plane, one seen by the colour camera alone on the colour
// plane, each whitened with its plane's error (s^2 I + B C B^T, B = dr/dP). A plane without a
// stated covariance is given the plane pairs' residual variances.
// Levenberg-Marquardt on the left perturbations of both links and, per plane, a rotation
// of n in its tangent plane and a step of d; the links' covariance is the 12 x 12 block of
// H^-1 (the planes marginalised).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "lkcalib/calib/plane_registration.h"
#include "lkcalib/correspondences/pose_observation.h"
#include "lkcalib/geometry/rigid_transform.h"

namespace lkcalib {

struct JointRigInput {
  const std::vector<PoseObservation>* depth = nullptr;  // planes in the depth frame
  const std::vector<PoseObservation>* color = nullptr;  // planes in the colour camera's
  double laser_depth_sigma = 0.0;                       // s_A, m
  double laser_camera_sigma = 0.0;                      // s_B, m
  // Of (n (x3), d), for planes without a covariance: the plane pairs' (plane_registration.h).
  Eigen::Vector4d pair_variance = Eigen::Vector4d::Zero();
};

struct JointRigEstimate {
  RigidTransform depth_from_laser;
  RigidTransform camera_from_depth;
  Eigen::Matrix<double, 12, 12> covariance;  // (w, t) of depth_from_laser, camera_from_depth
  int iterations = 0;
};

// d(camera_from_laser) / d(depth_from_laser, camera_from_depth) for left perturbations, with
// camera_from_laser = camera_from_depth * depth_from_laser:
// w = w_cd + R_cd w_dl, t = R_cd dt_dl + dt_cd - [R_cd t_dl]x w_cd.
Eigen::Matrix<double, 6, 12> CompositionJacobian(const RigidTransform& depth_from_laser,
                                                 const RigidTransform& camera_from_depth);

JointRigEstimate EstimateJointRig(const JointRigInput& input,
                                  const RigidTransform& initial_depth_from_laser,
                                  const RigidTransform& initial_camera_from_depth);

}  // namespace lkcalib
