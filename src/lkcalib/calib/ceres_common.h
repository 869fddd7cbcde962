// Shared Levenberg-Marquardt set-up for the Ceres-based solvers (t, rt, beam).
#pragma once

#include <ceres/ceres.h>

#include "lkcalib/calib/types.h"

namespace lkcalib {

ceres::Solver::Options LevenbergMarquardtOptions(const SolverOptions& options);

// Copies iterations, cost, convergence and the report from a Ceres summary.
void FillFromSummary(const ceres::Solver::Summary& summary, SolverResult* result);

}  // namespace lkcalib

namespace lkcalib {

// Which residual the rotation-and-translation problem uses.
enum class PoseMetric { kOrthogonal, kBeam };

// Levenberg-Marquardt on R (Eigen quaternion on ceres::EigenQuaternionManifold) and t
// with one residual a laser point in the given metric, started from `initial`. With
// options.compute_covariance, also the 6x6 covariance of (rotation vector in the depth
// frame, t), scaled by the residual variance 2 cost / (N - 6).
SolverResult SolveRotationTranslation(const std::string& method,
                                      const std::vector<PoseObservation>& observations,
                                      const RigidTransform& initial_depth_from_laser,
                                      const SolverOptions& options, PoseMetric metric);

}  // namespace lkcalib
