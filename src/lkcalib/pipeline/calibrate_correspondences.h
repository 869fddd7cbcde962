// `lkcalib calibrate`: a correspondence file through the observability checks, optional
// pose rejection and every requested solver (calib/registry.h) to the Table-1-style report
// (eval/calibration_report.h) and, when asked, `lkcalib-calibration/1`. The planes' camera
// frame (io/correspondences.h) names the calibration: depth_from_laser or
// camera_from_laser.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include "lkcalib/calib/observability.h"
#include "lkcalib/eval/calibration_report.h"

namespace lkcalib {

struct CalibrateRequest {
  std::string correspondences;  // lkcalib-correspondences/1
  std::string methods = "all";  // "all" or a comma list
  bool reject_poses = false;
  std::optional<double> threshold;  // per-pose RMS, m; automatic when absent
  std::uint64_t seed = 0;           // sampled pose subsets
  std::string loss = "none";        // none, huber:M, cauchy:M
  double min_normal_spread_deg = ObservabilityOptions().min_normal_spread_deg;
  bool limited_memory_hessian = false;  // rt-ipopt with L-BFGS
  std::string ground_truth;             // YAML with <frame>_from_laser: {R, t}; optional
  std::string output;                   // where to write the calibration; empty: nowhere
  // lkcalib-prior/1 (io/prior_file.h): rt as the maximum a posteriori estimate with it
  // (calib/prior_solver.h), which calibrates poses whose normals leave directions
  // unobservable; the other methods, which cannot take a prior, are not run.
  std::string prior;
  // rt-depth's (and auto's) prior on the depth unit: none, kinect or unknown
  // (DepthUnitPrior, calib/solvers/rotation_translation_depth.h).
  std::string unit_prior = "none";
  // The depth unit the planes' depth was made with (sensor/depth_unit.h) and where to write
  // it after rt-depth's correction (CorrectedUnit), so that one calibration's output is the
  // next one's --depth-unit; refused when rt-depth did not run or left the unit undetermined.
  std::string depth_unit, depth_unit_out;
};

// The report (also printed on `out`, with "wrote FILE" when written); notes on methods left
// out go to `notes`. InputError on bad input, with nothing written.
CalibrationReport CalibrateCorrespondences(const CalibrateRequest& request, std::ostream& out,
                                           std::ostream& notes);

}  // namespace lkcalib
