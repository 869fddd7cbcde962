// The sweep config, `lkcalib-sweep/1` (experiments/sweeps/README.md): its reading, the
// grid of settings it spans and the seed of each trial. Read strictly: every problem is
// an InputError naming the file and the field, found before the first trial runs.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "lkcalib/calib/solver.h"
#include "lkcalib/extraction/extract.h"
#include "lkcalib/io/yaml_fields.h"
#include "lkcalib/synthetic/synthetic_correspondences.h"

namespace lkcalib {

inline constexpr char kSweepFormat[] = "lkcalib-sweep/1";

struct SweepFactor {
  std::string name;               // its column in the output files
  std::vector<std::string> keys;  // dotted keys of the base it sets (or scales)
  bool scale = false;             // the values multiply the base's values of the keys
  std::vector<YAML::Node> values;
};

struct SweepConfig {
  std::string path;
  bool analytic = false;  // base: generate (analytic correspondences) or simulate
  YAML::Node base;        // the sim config tree (overlays merged) or the generate map
  // Paired (findings) mode: every trial also runs the base with `pair_overlay` merged
  // (same seed, so the same poses), e.g. the modified target against the chessboard; the
  // methods are then reported as "NAME/method" for both, and findings.csv says in what
  // share of the trials each of the paper's findings holds.
  std::string name;  // the base's target name in paired mode
  std::string pair_name;
  YAML::Node pair_overlay;
  bool paired() const { return !pair_name.empty(); }
  // The row labels of the method results: the methods, or NAME/method for both targets.
  std::vector<std::string> Labels() const;
  ExtractionOptions extraction;
  SolverOptions solver;
  std::vector<SweepFactor> factors;
  int trials = 1;
  std::vector<std::string> methods;
  std::uint64_t seed = 1;
  std::string fingerprint;  // the parsed config as text: a resumed or merged run must match
  int Settings() const;
};

SweepConfig ReadSweepConfig(const std::string& path);

struct SweepSetting {
  int index = 0;
  std::vector<std::string> labels;  // a factor's value as written, one a factor
  YAML::Node tree;                  // the base with the factors applied
};

// The grid, the last factor varying fastest. InputError when a key is not in the base.
std::vector<SweepSetting> ExpandSettings(const SweepConfig& config);

// The seed of one trial: from the config seed, the setting and the trial index only.
std::uint64_t TrialSeed(std::uint64_t config_seed, int setting, int trial);

// The analytic base (`base.generate`, `lkcalib generate`'s options under its flags'
// names) of one setting's tree.
SyntheticOptions ParseSweepGenerate(const YAML::Node& node, const YamlContext& context,
                                    const std::string& field);

}  // namespace lkcalib
