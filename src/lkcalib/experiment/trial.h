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
#include "lkcalib/synthetic/synthetic_correspondences.h"
#include "sim/simulator.h"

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
  // Methods that estimate extra parameters (rt-depth's unit), when their truth is known:
  // found - true by parameter name (SolverSpec::extras).
  ExtraTruth extra_errors;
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

TrialOutcome RunSimulatedTrial(const sim::SimulationConfig& config,
                               const ExtractionOptions& extraction,
                               const std::vector<std::string>& methods,
                               const SolverOptions& solver_options);

TrialOutcome RunAnalyticTrial(const SyntheticOptions& options,
                              const std::vector<std::string>& methods,
                              const SolverOptions& solver_options);

}  // namespace lkcalib
