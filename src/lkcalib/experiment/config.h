// The experiment config `lkcalib-experiment/1` (experiments/paper.yaml; Basalt-style):
// targets (a sim config with an overlay merged over it, or a dataset folder), methods,
// extraction options, which tables to build. Read strictly, with defaults filled in, and
// written back whole as the provenance of a run (`run.yaml`).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "lkcalib/io/yaml_fields.h"
#include "lkcalib/pipeline/extract_dataset.h"

namespace lkcalib {

struct TargetSpec {
  std::string name;
  std::string simulate;  // sim config path (resolved against the config's folder), or
  std::string dataset;   // dataset folder (resolved)
  YAML::Node overlay;    // merged over the sim config, may be null
};

struct ExperimentConfig {
  std::string path;
  std::vector<TargetSpec> targets;
  ExtractionOptions extraction;
  std::vector<std::string> methods;
  bool leave_one_pose_out = true;
  std::vector<std::string> table3_targets;  // the two targets compared by Table 3
  int figure_pose = 0;                      // the pose of Figures 1, 2 and 4
  std::string reference;  // the paper's numbers (experiments/paper/reference.yaml), optional
  // Paragraphs (markdown) for the README's "What moved" section: what changed since the
  // last committed run and why, with the revision the old numbers come from. Optional.
  std::vector<std::string> notes;
  // Where the findings are mapped beyond this experiment's setting (a sweep's results,
  // e.g. results/sweeps/findings/), named next to the findings in the README. Optional.
  std::string findings_map;
};

ExperimentConfig ReadExperimentConfig(const std::string& path);

// `relative` read against the folder of the config at `config_path` (absolute paths
// unchanged): how every path in an experiment, sensor or sweep config is resolved.
std::string ResolveConfigPath(const std::string& config_path, const std::string& relative);

// A config's `methods:` ("all", a comma list or a YAML list; every built method when the
// key is absent) in table order; InputError naming the file otherwise.
std::vector<std::string> ParseMethods(const YAML::Node& methods, const YamlContext& context,
                                      const std::string& path);

// An overlay given inline (a map) or as the path of a YAML file holding one (relative to
// the config at config_path); InputError names `field` otherwise.
YAML::Node ReadOverlay(const YAML::Node& node, const YamlContext& context,
                       const std::string& config_path, const std::string& field);

// The sim config a target resolves to: its file (with its own `base`) and the overlay.
YAML::Node ResolvedSimConfig(const TargetSpec& spec);

}  // namespace lkcalib
