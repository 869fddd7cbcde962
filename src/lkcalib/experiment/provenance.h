// What a result folder needs to be reproduced (Basalt's resolved config, plus what it
// lacks): the config as parsed with every default, each target's resolved sim config and
// seeds, lkcalib's version and git revision (taken at configure time) and the versions
// of the libraries it was built with.
#pragma once

#include <string>
#include <vector>

#include "lkcalib/experiment/config.h"

namespace lkcalib {

// `run.yaml`: the command, the date, versions, then the resolved config. The resolved sim
// configs are given by target, in the order of config.targets (empty for datasets).
std::string FormatRunYaml(const ExperimentConfig& config, const std::string& command,
                          const std::vector<YAML::Node>& resolved_sim_configs);

// `run.yaml` of a report whose config is written back as read (the sensor report, the
// fusion experiment): the command, lkcalib's version line, the libraries, the config file
// and `resolved` under the key `resolved_key`.
std::string FormatReportRunYaml(const std::string& command, const std::string& config_path,
                                const std::string& resolved_key, const YAML::Node& resolved);

// One line a library: "Ceres 2.1.0, Eigen 3.4.0, ...".
std::string LibraryVersions();

}  // namespace lkcalib
