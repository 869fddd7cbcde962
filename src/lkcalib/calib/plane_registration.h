// The rigid transform between two cameras from the same planes seen by both (the boards of
// a capture, in the depth camera's frame and in a colour camera's): a plane n_a . p = d_a
// in frame a is, in frame b = T a with T = (R, t), the plane n_b = R n_a,
// d_b = d_a + n_b . t. Rotation first by Kabsch (the orthogonal Procrustes problem on the
// normals: Arun, Huang & Blostein, PAMI 1987), translation by least squares on the
// distances, then Gauss-Newton on both with the residuals r_n = R n_a - n_b (3) and
// r_d = d_a + (R n_a) . t - d_b, each weighted by its standard deviation estimated from
// the residuals themselves: s_n^2 = sum |r_n|^2 / (2 m - 3) (two normal components a
// plane, three rotation parameters), s_d^2 = sum r_d^2 / (m - 3). The covariance of
// (rotation vector in frame b, t) is then (J^T W J)^-1. Rotations as the left perturbation
// R = exp([w]x) R, as for every extrinsic's covariance (calib/solver.h).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "lkcalib/geometry/plane.h"
#include "lkcalib/geometry/rigid_transform.h"

namespace lkcalib {

struct PlanePair {
  int id = 0;
  Plane in_a;  // the plane in the source frame (the depth camera's)
  Plane in_b;  // the same plane in the target frame (the colour camera's)
};

struct PlaneRegistration {
  RigidTransform b_from_a;
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  double normal_sigma = 0.0;    // s_n, per normal component (about rad)
  double distance_sigma = 0.0;  // s_d, m
};

// A plane pair's two residuals at `b_from_a`: the angle between R n_a and n_b (rad) and
// r_d (m).
struct PlanePairResidual {
  double angle = 0.0;
  double distance = 0.0;
};
PlanePairResidual PlanePairResidualAt(const PlanePair& pair, const RigidTransform& b_from_a);

// The rows of r_n (3) and r_d (1) in (w, t) at `b_from_a`.
void PlanePairJacobian(const PlanePair& pair, const RigidTransform& b_from_a,
                       Eigen::Matrix<double, 4, 6>* jacobian, Eigen::Vector4d* residual);

// Empty with `failure` saying why when the pairs cannot determine the transform: fewer than
// 4 (the distances' sigma needs one more than the translation's 3 unknowns), or normals that
// do not span 3-D (every normal within `min_normal_spread_deg` of a plane leaves the
// translation along its normal free).
std::optional<PlaneRegistration> RegisterPlanes(const std::vector<PlanePair>& pairs,
                                                double min_normal_spread_deg, std::string* failure);

}  // namespace lkcalib
