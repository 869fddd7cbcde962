#include "lkcalib/experiment/sweep_config.h"

#include <limits>
#include <set>
#include <sstream>

#include "lkcalib/calib/registry.h"
#include "lkcalib/experiment/config.h"
#include "lkcalib/io/yaml_section.h"
#include "lkcalib/pipeline/extract_dataset.h"
#include "sim/simulator.h"

namespace lkcalib {
namespace {

// `lkcalib generate`'s options under the names of its flags.
const YamlFieldTable<SyntheticOptions> kGenerateFields = {
    {"poses", &SyntheticOptions::num_poses, "board poses a trial", 3, 1000},
    {"points", &SyntheticOptions::points_per_pose, "laser points a pose", 2, 100000},
    {"min_distance", &SyntheticOptions::min_distance, "nearest board centre (m), > 0"},
    {"max_distance", &SyntheticOptions::max_distance, "farthest board centre (m), >= min"},
    {"max_tilt_deg", &SyntheticOptions::max_tilt_deg, "largest yaw and pitch (deg), [0, 60)"},
    {"max_azimuth_deg", &SyntheticOptions::max_azimuth_deg, "largest direction off axis (deg)"},
    {"target_size", &SyntheticOptions::target_size, "board side (m), > 0"},
    {"range_noise", &SyntheticOptions::range_noise, "laser range sigma (m)", 0.0},
    {"normal_noise_deg", &SyntheticOptions::normal_noise_deg, "plane normal sigma (deg)", 0.0},
    {"distance_noise", &SyntheticOptions::distance_noise, "plane distance sigma (m)", 0.0},
    {"rig_perturbation_deg", &SyntheticOptions::rig_perturbation_deg,
     "random rotation of the paper's rig (deg)"},
    {"rig_perturbation_m", &SyntheticOptions::rig_perturbation_m,
     "random offset of its translation (m)"},
};

const YamlFieldTable<SweepConfig> kSweepFields = {
    {"trials", &SweepConfig::trials, "Monte-Carlo trials a setting", 1, 1000000, kRequired},
    {"seed", &SweepConfig::seed, "the sweep's seed; each trial's is drawn from it", 0,
     std::numeric_limits<int>::max(), kRequired},
};

// Every key of kGenerateFields with its default.
YAML::Node GenerateDefaults(const YamlContext& context) {
  YAML::Node node(YAML::NodeType::Map);
  SyntheticOptions defaults;
  YamlSection(YAML::Node(), context, "base.generate", KeysOf(kGenerateFields), node)
      .Read(kGenerateFields, &defaults);
  return node;
}

// ------------------------------------------------------------------ settings

YAML::Node* Walk(YAML::Node* root, const std::string& dotted, const YamlContext& context,
                 const std::string& field, std::vector<YAML::Node>* keep) {
  std::stringstream parts(dotted);
  std::string part;
  YAML::Node node = *root;
  std::vector<std::string> names;
  while (std::getline(parts, part, '.')) names.push_back(part);
  if (names.empty()) context.Fail(field, "a dotted key of the base, e.g. laser.noise_sigma_near");
  for (size_t i = 0; i + 1 < names.size(); ++i) {
    if (!node.IsMap() || !node[names[i]].IsDefined())
      context.Fail(field, "a key of the base; '" + dotted + "' is not one");
    node.reset(node[names[i]]);
  }
  if (!node.IsMap() || !node[names.back()].IsDefined() || !node[names.back()].IsScalar())
    context.Fail(field, "a number or word of the base; '" + dotted + "' is not one");
  keep->push_back(node);
  return &keep->back();
}

std::string LastPart(const std::string& dotted) {
  const size_t dot = dotted.rfind('.');
  return dot == std::string::npos ? dotted : dotted.substr(dot + 1);
}

}  // namespace

SyntheticOptions ParseSweepGenerate(const YAML::Node& node, const YamlContext& context,
                                    const std::string& field) {
  SyntheticOptions o;
  YAML::Node resolved(YAML::NodeType::Map);
  YamlSection(node, context, field, KeysOf(kGenerateFields), resolved).Read(kGenerateFields, &o);
  if (!(o.min_distance > 0) || !(o.max_distance >= o.min_distance) ||
      !(o.max_tilt_deg >= 0 && o.max_tilt_deg < 60) || !(o.target_size > 0)) {
    context.Fail(field,
                 "expected 0 < min_distance <= max_distance, max_tilt_deg in [0, 60), "
                 "target_size > 0");
  }
  return o;
}

std::vector<std::string> SweepConfig::Labels() const {
  if (!paired()) return methods;
  std::vector<std::string> labels;
  for (const std::string& target : {name, pair_name})
    for (const std::string& method : methods) labels.push_back(target + "/" + method);
  return labels;
}

int SweepConfig::Settings() const {
  int count = 1;
  for (const SweepFactor& factor : factors) count *= static_cast<int>(factor.values.size());
  return count;
}

std::uint64_t TrialSeed(std::uint64_t config_seed, int setting, int trial) {
  // splitmix64 over the three numbers: independent streams, no dependence on the order in
  // which trials run.
  auto mix = [](std::uint64_t z) {
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  const std::uint64_t value = mix(mix(mix(config_seed) ^ static_cast<std::uint64_t>(setting)) ^
                                  static_cast<std::uint64_t>(trial));
  return value >> 33;  // fits the configs' non-negative 31-bit seeds
}

SweepConfig ReadSweepConfig(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  const YamlContext context(path, "");
  if (!root.IsMap()) context.Fail("document", "a map", root);
  YAML::Node resolved(YAML::NodeType::Map);  // the fingerprint below is what is kept
  const YamlSection top(root, context, "",
                        KeysOf(kSweepFields, {"format", "description", "base", "extraction",
                                              "factors", "methods", "loss"}),
                        resolved);
  std::string description, loss;
  top.RequireFormat(kSweepFormat);
  top.Get("description", &description);
  SweepConfig config;
  config.path = path;

  const YAML::Node base = context.Require(root, "", "base");
  RequireKnownKeys(base, context, "base", {"simulate", "overlay", "generate", "name", "pair"});
  if (base["generate"]) {
    if (base["simulate"] || base["overlay"])
      context.Fail("base", "either generate or simulate (with an overlay), not both");
    config.analytic = true;
    const YAML::Node generate = base["generate"];
    YAML::Node tree = GenerateDefaults(context);
    if (!generate.IsNull()) {
      RequireKnownKeys(generate, context, "base.generate", KeysOf(kGenerateFields));
      tree = MergeYaml(tree, generate);
    }
    ParseSweepGenerate(tree, context, "base.generate");
    config.base = tree;
  } else if (base["simulate"]) {
    const std::string sim_path =
        ResolveConfigPath(path, context.String(base["simulate"], "base.simulate"));
    YAML::Node overlay;
    if (base["overlay"]) overlay = ReadOverlay(base["overlay"], context, path, "base.overlay");
    // Every key with its default: factors can name any of them.
    config.base =
        sim::ParseSimulationConfig(MergeYaml(LoadYamlWithBase(sim_path), overlay), sim_path)
            .resolved;
    if (base["pair"]) {
      const YAML::Node pair = base["pair"];
      RequireKnownKeys(pair, context, "base.pair", {"name", "overlay"});
      config.name = base["name"] ? context.String(base["name"], "base.name") : "first";
      config.pair_name =
          context.String(context.Require(pair, "base.pair", "name"), "base.pair.name");
      if (config.pair_name == config.name)
        context.Fail("base.pair.name", "expected a name other than base.name");
      config.pair_overlay = ReadOverlay(context.Require(pair, "base.pair", "overlay"), context,
                                        path, "base.pair.overlay");
    } else if (base["name"]) {
      context.Fail("base.name", "only with base.pair (the paired, findings mode)");
    }
  } else {
    context.Fail("base", "expected 'simulate' (a sim config) or 'generate' (analytic)");
  }

  config.extraction = ParseExtractionOptions(root["extraction"], context, "extraction");
  if (top.Has("loss")) {
    top.Get("loss", &loss);
    std::string error;
    const std::optional<RobustLoss> parsed = RobustLoss::Parse(loss, &error);
    if (!parsed) context.Fail("loss", error);
    config.solver.loss = *parsed;
  }
  config.solver.rt.compute_covariance = false;  // not used by the sweep

  const YAML::Node factors = context.Require(root, "", "factors");
  if (!factors.IsSequence() || factors.size() == 0)
    context.Fail("factors", "a list of {key or scale, values}", factors);
  std::set<std::string> names;
  for (size_t i = 0; i < factors.size(); ++i) {
    const std::string field = "factors[" + std::to_string(i) + "]";
    RequireKnownKeys(factors[i], context, field, {"name", "key", "scale", "values"});
    SweepFactor factor;
    if (factors[i]["key"] && factors[i]["scale"])
      context.Fail(field, "either key (set) or scale (multiply), not both");
    if (factors[i]["key"]) {
      factor.keys.push_back(context.String(factors[i]["key"], field + ".key"));
    } else if (factors[i]["scale"]) {
      factor.scale = true;
      const YAML::Node keys = factors[i]["scale"];
      if (keys.IsScalar()) {
        factor.keys.push_back(keys.Scalar());
      } else if (keys.IsSequence() && keys.size() > 0) {
        for (size_t k = 0; k < keys.size(); ++k)
          factor.keys.push_back(context.String(keys[k], field + ".scale"));
      } else {
        context.Fail(field + ".scale", "a dotted key or a list of them", keys);
      }
    } else {
      context.Fail(field, "expected 'key' (a dotted key set to each value) or 'scale'");
    }
    factor.name = factors[i]["name"] ? context.String(factors[i]["name"], field + ".name")
                                     : (factor.scale ? "scale_" + LastPart(factor.keys[0])
                                                     : LastPart(factor.keys[0]));
    if (!names.insert(factor.name).second)
      context.Fail(field + ".name", "expected unique factor names, '" + factor.name + "' repeats");
    const YAML::Node values = context.Require(factors[i], field, "values");
    if (!values.IsSequence() || values.size() == 0)
      context.Fail(field + ".values", "a non-empty list", values);
    for (size_t k = 0; k < values.size(); ++k) {
      if (!values[k].IsScalar()) context.Fail(field + ".values", "numbers or words", values[k]);
      if (factor.scale) context.FiniteDouble(values[k], field + ".values");
      factor.values.push_back(values[k]);
    }
    config.factors.push_back(factor);
  }
  if (config.Settings() > 100000) context.Fail("factors", "expected at most 100000 settings");
  top.Read(kSweepFields, &config);
  config.methods = ParseMethods(root["methods"], context, path);
  if (config.analytic) {
    // Analytic correspondences have no depth camera: "all" leaves out what needs one.
    const YAML::Node methods = root["methods"];
    const bool all = !methods.IsDefined() || methods.IsNull() ||
                     (methods.IsScalar() && methods.Scalar() == "all");
    const DepthCameraFilter filter = KeepMethodsWithoutDepthCamera(all, &config.methods);
    if (!filter.refused.empty()) {
      context.Fail("methods", filter.refused +
                                  " needs a depth camera's intrinsics: expected a simulated base "
                                  "(base.simulate), not base.generate");
    }
  }

  // Every setting must parse: a bad value is found now, not in a trial half-way.
  const std::vector<SweepSetting> settings = ExpandSettings(config);
  for (const SweepSetting& setting : settings) {
    const std::string source = path + ": setting " + std::to_string(setting.index);
    if (config.analytic) {
      ParseSweepGenerate(setting.tree, YamlContext(source, ""), "base.generate");
    } else {
      sim::ParseSimulationConfig(setting.tree, source);
      if (config.paired())
        sim::ParseSimulationConfig(MergeYaml(setting.tree, config.pair_overlay),
                                   source + " (pair)");
    }
  }

  YAML::Node fingerprint(YAML::NodeType::Map);
  fingerprint["format"] = kSweepFormat;
  fingerprint[config.analytic ? "generate" : "simulate"] = config.base;
  if (!config.analytic) fingerprint["extraction"] = FormatExtractionOptions(config.extraction);
  fingerprint["loss"] = config.solver.loss.ToString();
  if (config.paired()) {
    fingerprint["name"] = config.name;
    fingerprint["pair"]["name"] = config.pair_name;
    fingerprint["pair"]["overlay"] = config.pair_overlay;
  }
  for (const SweepFactor& factor : config.factors) {
    YAML::Node f(YAML::NodeType::Map);
    f["name"] = factor.name;
    for (const std::string& key : factor.keys) f[factor.scale ? "scale" : "key"].push_back(key);
    for (const YAML::Node& value : factor.values) f["values"].push_back(value.Scalar());
    fingerprint["factors"].push_back(f);
  }
  fingerprint["trials"] = config.trials;
  for (const std::string& method : config.methods) fingerprint["methods"].push_back(method);
  fingerprint["seed"] = config.seed;
  YAML::Emitter emitter;
  emitter << fingerprint;
  config.fingerprint = emitter.c_str();
  return config;
}

std::vector<SweepSetting> ExpandSettings(const SweepConfig& config) {
  const YamlContext context(config.path, "");
  std::vector<SweepSetting> settings;
  const int count = config.Settings();
  for (int index = 0; index < count; ++index) {
    SweepSetting setting;
    setting.index = index;
    setting.tree = YAML::Clone(config.base);
    int rest = index;
    std::vector<int> choice(config.factors.size());
    for (size_t f = config.factors.size(); f-- > 0;) {
      const int n = static_cast<int>(config.factors[f].values.size());
      choice[f] = rest % n;
      rest /= n;
    }
    for (size_t f = 0; f < config.factors.size(); ++f) {
      const SweepFactor& factor = config.factors[f];
      const YAML::Node& value = factor.values[choice[f]];
      setting.labels.push_back(value.Scalar());
      for (const std::string& key : factor.keys) {
        std::vector<YAML::Node> keep;
        const std::string field = "factors[" + std::to_string(f) + "]";
        YAML::Node* parent = Walk(&setting.tree, key, context, field, &keep);
        const std::string leaf = LastPart(key);
        if (factor.scale) {
          std::string where = field;
          where.append(": ").append(key);
          const double base_value = context.FiniteDouble((*parent)[leaf], where);
          (*parent)[leaf] = base_value * value.as<double>();
        } else {
          (*parent)[leaf] = YAML::Clone(value);
        }
      }
    }
    settings.push_back(setting);
  }
  return settings;
}

}  // namespace lkcalib
