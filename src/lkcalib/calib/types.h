// The data every solver shares: one observation per target pose (the plane seen by
// the depth camera and the laser points on the target, the n points p~_L of Eq. 4),
// solver options, and the result each solver returns.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "lkcalib/geometry/plane.h"
#include "lkcalib/geometry/rigid_transform.h"

namespace lkcalib {

struct PoseObservation {
  int id = 0;
  Plane plane_in_depth;
  std::vector<Eigen::Vector2d> points_in_laser;  // on the scan plane z = 0, metres
};

struct SolverOptions {
  int max_iterations = 200;
  // Tight enough that rt and rt-ipopt, which minimise the same cost, agree to 1e-6.
  double function_tolerance = 1e-16;
  double gradient_tolerance = 1e-16;
  double parameter_tolerance = 1e-14;
  bool compute_covariance = true;   // rt only: 6x6 covariance of (rotation, t)
  bool ipopt_exact_hessian = true;  // rt-ipopt: exact or limited-memory Hessian
  bool Check(std::string* error) const;
};

struct SolverResult {
  std::string method;
  RigidTransform depth_from_laser;
  int iterations = 0;
  double final_cost = 0.0;  // 1/2 sum of squared residuals in the method's own metric, m^2
  bool converged = false;
  double wall_time_s = 0.0;
  std::string message;  // the solver's own termination report
  // Covariance of (rotation vector in the depth frame [rad], translation [m]), rows and
  // columns in that order; left empty by solvers that do not compute it.
  std::optional<Eigen::Matrix<double, 6, 6>> covariance;
};

// Total number of laser points over the observations.
int CountPoints(const std::vector<PoseObservation>& observations);

}  // namespace lkcalib
