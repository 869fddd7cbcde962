// Shared Levenberg-Marquardt set-up for the Ceres-based solvers (t, rt, beam): options,
// the robust loss, the summary, and the R & t problem both rt and beam solve.
#pragma once

#include <ceres/ceres.h>

#include <string>
#include <vector>

#include "lkcalib/calib/solver.h"

namespace lkcalib {

ceres::Solver::Options LevenbergMarquardtOptions(const SolverOptions& options);

// The Ceres loss for a RobustLoss; null (plain least squares) for kNone. The problem
// takes ownership.
ceres::LossFunction* MakeLossFunction(const RobustLoss& loss);

// Copies iterations, cost, convergence and the report from a Ceres summary.
void FillFromSummary(const ceres::Solver::Summary& summary, SolverResult* result);

// Which residual the rotation-and-translation problem uses.
enum class PoseMetric { kOrthogonal, kBeam };

// Levenberg-Marquardt on R (Eigen quaternion on ceres::EigenQuaternionManifold) and t,
// started from `initial`, in the given metric: without a loss, orthogonal residuals
// compressed to three a pose (pose_compression.h) and beam residuals one block a pose;
// with options.loss, one residual block a laser point so the loss sees each point. With
// `compute_covariance`, also the 6x6 covariance of (rotation vector in the depth frame,
// t), scaled by the residual variance 2 cost / (N - 6), plus what the planes' own errors
// add when the observations carry their covariance (a colour camera's board planes).
SolverResult SolveRotationTranslation(const std::string& method,
                                      const std::vector<PoseObservation>& observations,
                                      const RigidTransform& initial_depth_from_laser,
                                      const SolverOptions& options, PoseMetric metric,
                                      bool compute_covariance);

}  // namespace lkcalib
