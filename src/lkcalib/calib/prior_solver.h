// rt with a prior on the extrinsic: the maximum a posteriori estimate when the poses leave
// directions unobservable (a board that only turns about the vertical; a horizontal scan
// plane), so that the data give what they can and the prior the rest.
//
// Minimises  sum_i r_i^2 / s^2 + |W_t (t - t0)|^2 + |W_r log(R R0^T)|^2  over (R, t), with
// r_i = n . (R p_i + t) - d the orthogonal residuals of Eq. (8), (R0, t0) the prior's
// nominal transform and W its inverse 1-sigmas along and about the parent's axes
// (geometry/transform_prior.h), by Levenberg-Marquardt on the left perturbation
// R = exp([w]x) R (w in the parent's frame). s, the laser residuals' standard deviation,
// is estimated from the data: s^2 = sum r_i^2 / (N - p), p = trace(H_data H^-1) the
// parameters the data determine (the effective degrees of freedom of a penalised fit:
// Hastie, Tibshirani & Friedman, "The Elements of Statistical Learning", 2nd ed., 7.6),
// re-solving until s settles. The posterior covariance is H^-1, H = J^T J / s^2 + W^2.
// Each component (rx ry rz tx ty tz) is then said to come from the data, the prior, or
// both, by the share of its posterior information the data give,
// 1 - sigma_post^2 / sigma_prior^2: above 0.9 the data, below 0.1 the prior.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "lkcalib/calib/solver.h"
#include "lkcalib/correspondences/pose_observation.h"
#include "lkcalib/geometry/transform_prior.h"

namespace lkcalib {

struct PriorComponent {
  std::string name;          // rx ry rz (rad) tx ty tz (m), the parent's axes
  double estimate = 0.0;     // rotation: about the axis from the nominal; translation: t_i
  double nominal = 0.0;      // the prior's value (0 for rotations)
  double prior_sigma = 0.0;  // the prior's 1-sigma
  double posterior_sigma = 0.0;
  double data_share = 0.0;  // 1 - posterior^2 / prior^2
  std::string source;       // "data", "prior", "data and prior"
};

struct PriorSolution {
  SolverResult result;  // method "rt", the MAP transform and its posterior covariance
  std::array<PriorComponent, 6> components;
  double point_sigma = 0.0;      // s, m
  double data_parameters = 0.0;  // p
  std::string source;            // the prior's file
};

// `observations` as the solvers take them (planes in the parent's frame).
PriorSolution SolveWithPrior(const std::vector<PoseObservation>& observations,
                             const TransformPrior& prior, const SolverOptions& options);

// One line a component: estimate +- posterior sigma, the prior's sigma, where it came from.
std::string FormatPriorComponents(const PriorSolution& solution);

}  // namespace lkcalib
