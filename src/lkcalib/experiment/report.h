// An experiment's tables and README, computed from its runs: the errors behind every
// statistic (errors.csv), Table 1 (csv, markdown, LaTeX), Kruskal-Wallis between methods
// (Table 2) and between targets (Table 3), in sample or leave-one-pose-out; and a README
// that sets every number beside the paper's and says, from the numbers, which findings
// hold.
#pragma once

#include <string>
#include <vector>

#include "lkcalib/experiment/config.h"
#include "lkcalib/experiment/reference.h"
#include "lkcalib/experiment/runner.h"

namespace lkcalib {

struct ExperimentTables {
  std::string errors_csv, table1_csv, table1_md, table1_tex, table2_csv, table3_csv;
};

ExperimentTables BuildTables(const std::vector<TargetRun>& runs, const ExperimentConfig& config,
                             bool lopo);

// `ground_truth_errors.csv`: per target with a known truth and method, the rotation and
// translation error, and for rt-depth the unit's scale and offset errors (found - true);
// empty when no target has a truth.
std::string BuildGroundTruthErrors(const std::vector<TargetRun>& runs);

std::string BuildReadme(const std::vector<TargetRun>& runs, const ExperimentConfig& config,
                        const PaperReference& reference, const std::string& command);

}  // namespace lkcalib
