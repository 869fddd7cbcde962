// Everything `lkcalib calibrate` reports for one run: per method the solver's result,
// the per-point errors' Table 1 statistics in both metrics, overall and per-pose RMS,
// and which poses were used. Built once, then printed as a table or written as
// `lkcalib-calibration/1`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lkcalib/calib/observability.h"
#include "lkcalib/calib/pose_rejection.h"
#include "lkcalib/calib/prior_solver.h"
#include "lkcalib/calib/solver.h"
#include "lkcalib/eval/metrics.h"
#include "lkcalib/eval/summary.h"

namespace lkcalib {

struct MethodReport {
  SolverResult result;
  PoseRms overall_rms;
  SummaryStatistics orthogonal;  // of |error| over every laser point of the poses used
  SummaryStatistics beam;
  std::vector<PoseRms> pose_rms;  // every pose of the input, used or rejected
};

struct CalibrationReport {
  std::string source;
  int num_points = 0;
  std::vector<MethodReport> methods;
  std::vector<int> poses_used;
  std::vector<int> poses_rejected;
  std::optional<PoseRejectionResult> rejection;
  std::optional<ObservabilityReport> observability;  // of the poses used
  std::optional<RigidTransform> ground_truth;        // <camera_frame>_from_laser, when known
  // The frame of the planes and so of every method's transform: `depth` (depth_from_laser)
  // or `camera` (a colour camera's camera_from_laser; io/correspondences.h).
  std::string camera_frame = "depth";
  // With a prior (calibrate --prior): the one method, rt, is its MAP estimate; which
  // components came from the data and which from the prior.
  std::optional<PriorSolution> prior;
  std::string observability_note;  // without the prior: what the poses leave unobservable
};

// Evaluates each result on the poses used (`used`) and every pose (`all`, for per-pose RMS).
CalibrationReport BuildCalibrationReport(const std::vector<PoseObservation>& all,
                                         const std::vector<PoseObservation>& used,
                                         const std::vector<SolverResult>& results);

// The Table-1-style text table, in centimetres, both metrics, every method, followed
// by one line a method with convergence, iterations and wall time.
std::string FormatTable(const CalibrationReport& report);

// `lkcalib-calibration/1` YAML (docs/design.md), deterministic: no wall times or dates.
std::string FormatCalibrationYaml(const CalibrationReport& report);

}  // namespace lkcalib
