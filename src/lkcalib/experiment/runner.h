// One target of an experiment, end to end: simulate (or read) a dataset, extract the
// correspondences, check observability, calibrate with every method, and collect the
// absolute reprojection errors in both metrics, in sample (as the paper) and
// leave-one-pose-out (calibrate without a pose, measure on it).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lkcalib/calib/solver.h"
#include "lkcalib/experiment/config.h"

namespace lkcalib {

// Absolute errors of one method, one entry a laser point, in pose order.
struct ErrorSample {
  std::vector<int> pose;
  std::vector<int> point;
  std::vector<double> orthogonal;
  std::vector<double> beam;
  const std::vector<double>& Values(const std::string& metric) const {
    return metric == "orthogonal" ? orthogonal : beam;
  }
};

struct TargetRun {
  std::string name;
  std::string dataset_folder;
  std::vector<PoseObservation> observations;
  std::vector<SolverResult> results;             // in sample, per method
  std::map<std::string, ErrorSample> in_sample;  // per method
  std::map<std::string, ErrorSample> lopo;       // per method
  std::optional<RigidTransform> ground_truth;
  std::string unit_error;  // the simulated depth camera's own calibration error, if any
  // The true values of the solvers' extra parameters (simulated targets: the depth unit's
  // error, which rt-depth should find).
  ExtraTruth true_extras;
  YAML::Node resolved_sim_config;  // every key the simulator parsed (simulated targets)
  ExtractionResult extraction;     // the cloud kept for config.figure_pose
};

// Simulated targets are written to `out`/datasets/NAME first.
TargetRun RunTarget(const TargetSpec& spec, const ExperimentConfig& config, const std::string& out);

// Mean absolute error of a method in a metric.
double MeanError(const TargetRun& run, const std::string& method, const std::string& metric,
                 bool lopo);

}  // namespace lkcalib
