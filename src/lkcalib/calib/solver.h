// The one shape every solver of the paper has (Section 2.3), so that the registry, the
// CLI, the experiments and pose rejection drive any of them alike: observations and an
// initial transform in, a SolverResult out, or the reason there is none (failure is a
// value, COLMAP-style, never an exception). The options are common (Levenberg-Marquardt
// tolerances, the robust loss) or belong to one solver (`rt`, `rt_ipopt`).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "lkcalib/correspondences/pose_observation.h"
#include "lkcalib/geometry/depth_correction.h"
#include "lkcalib/geometry/rigid_transform.h"

namespace lkcalib {

// A robust loss rho(s) on each laser point's squared residual s (Ceres' HuberLoss and
// CauchyLoss, `scale` in metres); kNone is plain least squares, as in the paper.
struct RobustLoss {
  enum class Kind { kNone, kHuber, kCauchy };
  Kind kind = Kind::kNone;
  double scale = 0.0;
  bool enabled() const { return kind != Kind::kNone; }
  // "huber:0.02", "cauchy:0.05" or "none"; what Parse reads.
  std::string ToString() const;
  // Empty with `error` set when the text is not of that form.
  static std::optional<RobustLoss> Parse(const std::string& text, std::string* error);
};

struct SolverOptions {
  // Levenberg-Marquardt (t, rt, beam). Tight enough that rt and rt-ipopt, which
  // minimise the same cost, agree to 1e-6.
  int max_iterations = 200;
  double function_tolerance = 1e-16;
  double gradient_tolerance = 1e-16;
  double parameter_tolerance = 1e-14;
  RobustLoss loss;  // t, rt and beam; linear and rt-ipopt are least squares by definition

  struct RotationTranslation {
    bool compute_covariance = true;  // 6x6 covariance of (rotation, t)
  } rt;
  struct Ipopt {
    bool exact_hessian = true;  // exact or limited-memory (L-BFGS) Hessian
  } rt_ipopt;
  struct DepthUnit {
    // b f (m px) of the nominal constants that turned the planes' disparity into metres:
    // baseline x fx of the correspondences' depth_camera block; 0 when unknown, and then
    // rt-depth refuses to run.
    double baseline_focal = 0.0;
    // rt-depth marks its unit undetermined when the poses leave the scale's or the
    // offset's standard deviation above these: about the spread of real units (docs/sensors.md:
    // focal 571-594 px, a uniform +-2 % with sd 1.2 %; offsets within +-0.5 px, sd
    // 0.29 px), where the estimate carries no information about the unit.
    double max_scale_sd = 0.0115;
    double max_offset_sd_px = 0.29;
  } depth_unit;

  bool Check(std::string* error) const;
};

// What `rt-depth` found about the depth camera itself (geometry/depth_correction.h).
struct DepthUnitResult {
  DepthCorrection correction;
  double baseline_focal = 0.0;  // b f of the nominal constants the correction applies to
  double scale_sd = 0.0, offset_sd_px = 0.0;  // from the 8x8 covariance (0 when not computed)
  // Largest |correlation| of the scale and of the offset with one of the extrinsic's six
  // parameters, and that parameter's name (rx, ry, rz, tx, ty, tz).
  double scale_max_correlation = 0.0, offset_max_correlation = 0.0;
  std::string scale_correlated_with, offset_correlated_with;
  // Covariance of (rotation vector, t, scale, offset), in that order.
  std::optional<Eigen::Matrix<double, 8, 8>> covariance;
  // False when the scale's or the offset's standard deviation is above the spread of real
  // units (SolverOptions::depth_unit): the extrinsic stands, the correction should not be
  // applied; `warning` says why and what the capture lacks.
  bool determined = true;
  std::string warning;
};

struct SolverResult {
  std::string method;
  RigidTransform depth_from_laser;
  int iterations = 0;
  double final_cost = 0.0;  // 1/2 sum of (robustified) squared residuals, own metric, m^2
  bool converged = false;
  double wall_time_s = 0.0;
  std::string message;  // the solver's own termination report
  RobustLoss loss;      // what the solver minimised
  // Covariance of (rotation vector in the depth frame [rad], translation [m]), rows and
  // columns in that order; left empty by solvers that do not compute it.
  std::optional<Eigen::Matrix<double, 6, 6>> covariance;
  // Set by solvers that also estimate the depth camera's own error (rt-depth): the planes
  // this transform fits are the measured ones corrected by it (CorrectedObservations).
  std::optional<DepthUnitResult> depth_correction;
};

// The observations as `result` sees them: the planes corrected by its depth correction,
// when it has one (how every error of an rt-depth result is measured); otherwise a copy.
std::vector<PoseObservation> CorrectedObservations(const std::vector<PoseObservation>& observations,
                                                   const SolverResult& result);

// A solver's answer: a result, or why there is none (too few poses, a rank-deficient
// system). `failure` names the solver and what is missing.
struct SolverOutcome {
  std::optional<SolverResult> result;
  std::string failure;
  bool ok() const { return result.has_value(); }
  static SolverOutcome Success(SolverResult result) { return {std::move(result), {}}; }
  static SolverOutcome Failure(std::string reason) { return {std::nullopt, std::move(reason)}; }
};

using SolveFunction = SolverOutcome (*)(const std::vector<PoseObservation>& observations,
                                        const RigidTransform& initial_depth_from_laser,
                                        const SolverOptions& options);

// One row of the solver table (registry.cc). RunMethods checks `min_poses` before it
// calls `solve`, so a solver sees at least that many poses; what the solver checks
// itself is what the count cannot tell (rank, observability).
struct SolverSpec {
  const char* name;           // in --methods, configs and every output file
  const char* paper_name;     // its column in the paper's Table 1
  int min_poses;              // fewer cannot determine the unknowns
  const char* min_poses_why;  // why, for the failure message ("6 unknowns, 2 equations a pose")
  bool needs_initial;         // started from `linear`'s solution; otherwise the start is ignored
  bool needs_depth_camera;    // needs SolverOptions::depth_unit.baseline_focal (rt-depth)
  SolveFunction solve;        // null when the solver was not built
  const char* not_built_reason = "";
  bool available() const { return solve != nullptr; }
};

}  // namespace lkcalib
