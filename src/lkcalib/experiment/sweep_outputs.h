// The files of a sweep folder from its stored trials (sweep.h): trials.csv (one row a
// method of a trial), summary.csv (per setting and method: RMSE and median errors, the
// Cramer-Rao bound and the efficiency against it), findings.csv (paired mode), timing.csv
// and run.yaml. Every number is printed at fixed precision, so the bytes depend on the
// trials only.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "lkcalib/experiment/sweep_config.h"
#include "lkcalib/experiment/sweep_store.h"

namespace lkcalib {

void WriteSweepOutputs(const SweepConfig& config, const std::vector<SweepSetting>& settings,
                       const std::vector<StoredTrial>& trials, const std::filesystem::path& out,
                       const std::string& command);

}  // namespace lkcalib
