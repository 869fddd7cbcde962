// `lkcalib experiment CONFIG --out DIR`, the library side: every target of the config run
// (runner.h), then in DIR the correspondences of each target, errors.csv, Tables 1-3 in
// sample and leave-one-pose-out, the data of Figures 1, 2 and 4, a README computed from
// the numbers (report.h), and run.yaml (the resolved config, seeds, git revision and
// library versions: the only file that changes from run to run). A config of format
// lkcalib-sensors/1 runs the sensor report instead (sensor_report.h), one of format
// lkcalib-fusion/1 the fusion experiment (fusion_experiment.h).
#pragma once

#include <string>

namespace lkcalib {

struct ExperimentSummary {
  // Table 1 of every target, in sample, as markdown; for a sensor report
  // (sensor_report.h) the count of sensor properties within tolerance.
  std::string table1_md;
};

ExperimentSummary RunExperiment(const std::string& config_path, const std::string& out_folder);

}  // namespace lkcalib
