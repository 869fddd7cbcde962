// One Monte-Carlo trial of a sweep (sweep.h): a capture simulated and extracted in memory
// (the renderer's frames go to the extractor without PNG or CSV, through the same
// ExtractPose as `lkcalib extract`), or analytic correspondences (`lkcalib generate`),
// then every method, each compared with the ground truth; and the Fisher information of
// (rotation, translation) at the true extrinsic, whose inverse is the Cramer-Rao bound.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lkcalib/calib/solver.h"
#include "lkcalib/pipeline/extract_dataset.h"
#include "sim/simulator.h"
#include "sim/synthetic/synthetic_correspondences.h"

namespace lkcalib {

struct MethodTrial {
  std::string method;
  bool ok = false;
  std::string failure;          // why the method gave no result (ok false)
  double rot_err_deg = 0.0;     // geodesic angle to the true rotation
  double trans_err_mm = 0.0;    // distance to the true translation
  double reproj_mean_cm = 0.0;  // mean absolute orthogonal error over the points
  bool converged = false;
  double solve_s = 0.0;  // wall time (not part of any byte-compared output)
  // Methods that estimate the depth unit (rt-depth), when the truth is known: found - true.
  bool has_unit = false;
  double scale_err = 0.0, offset_err_px = 0.0;
  // Absolute reprojection errors (m), one a laser point, for the findings (not stored).
  std::vector<double> orthogonal_errors, beam_errors;
};

struct TrialOutcome {
  std::vector<MethodTrial> methods;  // in the order asked
  int poses_used = 0;                // poses that gave a correspondence
  int points = 0;                    // laser points over them
  std::string failure;               // the trial as a whole (too few poses); methods empty
  // Trace of the Cramer-Rao bound's rotation block (rad^2) and translation block (m^2);
  // 0 when the information is singular.
  double rot_crlb_trace = 0.0;
  double trans_crlb_trace = 0.0;
  double render_s = 0.0, extract_s = 0.0, solve_s = 0.0;  // wall times
  double bound_s = 0.0;                                   // the Cramer-Rao bound, wall time
};

// The capture of `config` extracted in memory; `poses` receives the simulated poses
// (frames, ground truth) when not null. The same correspondences as Simulate then
// ExtractDataset on the files, bit for bit (tests/experiments).
ExtractionResult ExtractSimulatedCapture(const sim::SimulationConfig& config,
                                         const ExtractionOptions& options,
                                         std::vector<sim::SimulatedPose>* poses = nullptr);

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

TrialOutcome RunSimulatedTrial(const sim::SimulationConfig& config,
                               const ExtractionOptions& extraction,
                               const std::vector<std::string>& methods,
                               const SolverOptions& solver_options);

TrialOutcome RunAnalyticTrial(const SyntheticOptions& options,
                              const std::vector<std::string>& methods,
                              const SolverOptions& solver_options);

}  // namespace lkcalib
