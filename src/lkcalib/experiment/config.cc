#include "lkcalib/experiment/config.h"

#include <filesystem>
#include <set>

#include "lkcalib/calib/registry.h"
#include "lkcalib/io/yaml_fields.h"
#include "lkcalib/io/yaml_section.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;

const YamlFieldTable<ExperimentConfig> kExperimentFields = {
    {"leave_one_pose_out", &ExperimentConfig::leave_one_pose_out,
     "also calibrate without each pose in turn (Table 2)"},
    {"figure_pose", &ExperimentConfig::figure_pose, "the pose of Figures 1, 2 and 4", 0, 100000},
    {"reference", &ExperimentConfig::reference,
     "the paper's numbers (relative to this file), optional"},
    {"findings_map", &ExperimentConfig::findings_map,
     "where the findings are mapped beyond this setting (a sweep's results), optional"},
};

}  // namespace

std::string ResolveConfigPath(const std::string& config_path, const std::string& relative) {
  const fs::path p(relative);
  return p.is_absolute() ? relative
                         : (fs::path(config_path).parent_path() / p).lexically_normal().string();
}

std::vector<std::string> ParseMethods(const YAML::Node& methods, const YamlContext& context,
                                      const std::string& path) {
  if (!methods.IsDefined() || methods.IsNull()) return AvailableMethodNames();
  std::string list;
  if (methods.IsScalar()) {
    list = methods.Scalar();
  } else if (methods.IsSequence()) {
    for (size_t i = 0; i < methods.size(); ++i)
      list += (i ? "," : "") + context.String(methods[i], "methods");
  } else {
    context.Fail("methods", "'all' or a list of methods", methods);
  }
  return ParseMethodList(list, path + ": methods");
}

YAML::Node ReadOverlay(const YAML::Node& node, const YamlContext& context,
                       const std::string& config_path, const std::string& field) {
  if (node.IsScalar()) {
    // A file of its own (experiments/sim/overlays/), relative to the config.
    const std::string file = ResolveConfigPath(config_path, node.Scalar());
    YAML::Node overlay = LoadYamlFile(file);
    if (!overlay.IsMap())
      YamlContext(file, "").Fail("document", "a map merged over the sim config", overlay);
    return overlay;
  }
  if (!node.IsMap()) context.Fail(field, "a map merged over the sim config, or its file", node);
  return node;
}

YAML::Node ResolvedSimConfig(const TargetSpec& spec) {
  return MergeYaml(LoadYamlWithBase(spec.simulate), spec.overlay);
}

ExperimentConfig ReadExperimentConfig(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  const YamlContext context(path, "");
  if (!root.IsMap()) context.Fail("document", "a map with format and targets", root);
  YAML::Node resolved(YAML::NodeType::Map);  // not kept: the run writes its own run.yaml
  const YamlSection top(
      root, context, "",
      KeysOf(kExperimentFields, {"format", "targets", "methods", "extraction", "table3", "notes"}),
      resolved);
  ExperimentConfig config;
  config.path = path;
  top.RequireFormat("lkcalib-experiment/1");
  top.Read(kExperimentFields, &config);
  if (!config.reference.empty()) config.reference = ResolveConfigPath(path, config.reference);
  const YAML::Node targets = context.Require(root, "", "targets");
  if (!targets.IsSequence() || targets.size() == 0)
    context.Fail("targets", "a list of targets", targets);
  for (size_t i = 0; i < targets.size(); ++i) {
    const std::string field = "targets[" + std::to_string(i) + "]";
    TargetSpec spec;
    spec.name = context.String(context.Require(targets[i], field, "name"), field + ".name");
    if (targets[i]["simulate"]) {
      spec.simulate =
          ResolveConfigPath(path, context.String(targets[i]["simulate"], field + ".simulate"));
      if (targets[i]["overlay"])
        spec.overlay = ReadOverlay(targets[i]["overlay"], context, path, field + ".overlay");
    } else if (targets[i]["dataset"]) {
      spec.dataset =
          ResolveConfigPath(path, context.String(targets[i]["dataset"], field + ".dataset"));
    } else {
      context.Fail(field, "expected a 'simulate' (sim config) or 'dataset' (folder) key");
    }
    for (const TargetSpec& other : config.targets) {
      if (other.name == spec.name) context.Fail(field + ".name", "expected unique target names");
    }
    config.targets.push_back(spec);
  }
  config.methods = ParseMethods(root["methods"], context, path);
  config.extraction = ParseExtractionOptions(root["extraction"], context, "extraction");
  if (root["table3"]) {
    const YAML::Node t3 = root["table3"];
    if (!t3.IsSequence() || t3.size() != 2)
      context.Fail("table3", "a list of the two target names to compare", t3);
    for (size_t i = 0; i < 2; ++i) {
      const std::string name = context.String(t3[i], "table3");
      bool known = false;
      for (const TargetSpec& spec : config.targets) known = known || spec.name == name;
      if (!known) context.Fail("table3", "expected names listed in targets, got '" + name + "'");
      config.table3_targets.push_back(name);
    }
  }
  if (root["notes"]) {
    if (!root["notes"].IsSequence()) context.Fail("notes", "a list of paragraphs", root["notes"]);
    for (size_t i = 0; i < root["notes"].size(); ++i)
      config.notes.push_back(context.String(root["notes"][i], "notes[" + std::to_string(i) + "]"));
  }
  return config;
}

}  // namespace lkcalib
