// `lkcalib experiment experiments/fusion.yaml --out results/fusion` (format
// lkcalib-fusion/1): what the depth camera adds to the laser (the paper's Section 4), on
// simulated scenes with ground truth, and what calibration error costs.
//   1. A calibration capture (a sim config, the same rig as the scenarios) is simulated,
//      extracted and calibrated with every method (runner.h); calibration.yaml holds the
//      results, so that `lkcalib fuse` can be run on any scenario by hand.
//   2. Every scenario (experiments/fusion/*.yaml: furniture and scene.robot_height) is
//      simulated in memory pose by pose, with the true obstacle ranges of each beam
//      (sim/simulator.h, TrueObstacleRanges), and fused (fusion/fuse_scan.h) with the
//      true extrinsic and with each method's estimate (rt-depth's unit correction applied
//      when determined).
//   3. fusion_metrics.csv, one row a scenario and calibration, over the scenario's poses:
//      scenario,calibration,beams_with_obstacle,detected_laser,detected_fused,
//      median_range_error_fused_m,false_obstacle_beams (fusion/fusion_metrics.h).
//   4. For the calibrations listed in `maps`, the outputs of `lkcalib fuse` for the
//      figure pose: SCENARIO/CALIBRATION/fused/NNN.{csv,png} and overlay/NNN.png.
//   5. README.md (the table, computed from the numbers) and run.yaml.
#pragma once

#include <string>
#include <vector>

#include "lkcalib/fusion/fuse_scan.h"
#include "lkcalib/fusion/fusion_metrics.h"

namespace lkcalib {

struct FusionMetricsRow {
  std::string scenario;
  std::string calibration;  // "truth" or a method
  DetectionMetrics metrics;
};

struct FusionExperimentResult {
  std::vector<FusionMetricsRow> rows;  // scenario-major, truth first, then methods
  std::string metrics_csv;
};

// True when the file at `path` is a fusion experiment config (format lkcalib-fusion/1).
bool IsFusionExperimentConfig(const std::string& path);

// Runs the config into out_folder (created); InputError on a bad config.
FusionExperimentResult RunFusionExperiment(const std::string& config_path,
                                           const std::string& out_folder);

}  // namespace lkcalib
