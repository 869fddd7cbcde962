#include "lkcalib/experiment/sensor_report_config.h"

#include <algorithm>
#include <limits>

#include "lkcalib/experiment/config.h"
#include "lkcalib/io/yaml_section.h"

namespace lkcalib {
namespace {

using Config = SensorReportConfig;
constexpr double kIntMax = std::numeric_limits<int>::max();
constexpr double kAny = std::numeric_limits<double>::infinity();

const YamlFieldTable<Config> kTopFields = {
    {"simulate", &Config::simulate,
     "the sim config whose sensors are tested (relative to this file)", 0, 0, kRequired},
    {"seed", &Config::seed, "seed of every random draw of the report", 0, kIntMax, kRequired},
};
const YamlFieldTable<Config> kDepthFields = {
    {"distances", &Config::depth_distances, "distances of the flat wall (m)", 0.3, 10.0, kRequired},
    {"incidences_deg", &Config::depth_incidences_deg, "its angles of incidence (deg)", 0.0, 70.0,
     kRequired},
    {"window_px", &Config::window_px, "side of the image window measured (px)", 4, 200, kRequired},
};
const YamlFieldTable<Config> kCaptureFields = {
    {"erosion_px", &Config::erosion_px, "pixels taken off the target's edge in the ROI", 0, 50,
     kRequired},
};
const YamlFieldTable<Config> kLaserFields = {
    {"ranges", &Config::laser_ranges, "ranges of the flat wall (m)", 0.05, 30.0, kRequired},
    {"scans", &Config::scans, "scans a setting", 10, 100000, kRequired},
    {"crenel_ranges", &Config::crenel_ranges, "ranges of the chessboard (m)", 0.3, 10.0, kRequired},
    {"crenel_incidences_deg", &Config::crenel_incidences_deg, "its angles of incidence (deg)", 0.0,
     70.0, kRequired},
    {"dropout_range", &Config::dropout_range, "range of the dropout scene (m), > 0.3", -kAny, kAny,
     kRequired},
    {"dropout_incidences_deg", &Config::dropout_incidences_deg, "incidences, increasing (deg)", 0.0,
     80.0, kRequired},
    {"dropout_onset_fraction", &Config::dropout_onset_fraction,
     "dropout fraction that marks the onset, in (0, 1)", -kAny, kAny, kRequired},
    {"dropout_anchor_deg", &Config::dropout_anchor_deg, "incidence of the literature's onset (deg)",
     -kAny, kAny, kRequired},
};
const YamlFieldTable<Config> kSigmaAnchorFields = {
    {"file", &Config::sigma_anchor, "a `lkcalib laser-noise` ranges.csv (relative to this file)", 0,
     0, kRequired},
    {"from", &Config::sigma_anchor_from, "its intervals checked from (m)", 0.0, 30.0},
    {"to", &Config::sigma_anchor_to, "to (m)", 0.0, 30.0},
    {"source", &Config::sigma_anchor_source, "the recording it measured", 0, 0, kRequired},
};
const YamlFieldTable<Config> kCrenelAnchorFields = {
    {"range", &Config::crenel_anchor_range, "range of the literature's crenel (m), > 0.3", -kAny,
     kAny, kRequired},
    {"incidence_deg", &Config::crenel_anchor_incidence_deg, "its incidence, 0..70 deg", -kAny, kAny,
     kRequired},
    {"amplitude", &Config::crenel_anchor_amplitude, "its amplitude (m), > 0", -kAny, kAny,
     kRequired},
};

}  // namespace

SensorReportConfig ReadSensorReportConfig(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  const YamlContext context(path, "");
  YAML::Node resolved(YAML::NodeType::Map);  // not kept: the report writes its own
  if (!root.IsMap()) context.Fail("document", "a map", root);
  const YamlSection top(
      root, context, "",
      KeysOf(kTopFields, {"format", "models", "depth", "captures", "laser", "tolerances"}),
      resolved);
  top.RequireFormat("lkcalib-sensors/1");
  SensorReportConfig config;
  config.path = path;
  top.Read(kTopFields, &config);
  config.simulate = ResolveConfigPath(path, config.simulate);

  const YAML::Node models = context.Require(root, "", "models");
  if (!models.IsSequence() || models.size() == 0)
    context.Fail("models", "a list of models", models);
  for (size_t i = 0; i < models.size(); ++i) {
    const std::string field = "models[" + std::to_string(i) + "]";
    RequireKnownKeys(models[i], context, field, {"name", "overlay", "checked"});
    SensorReportModel model;
    model.name = context.String(context.Require(models[i], field, "name"), field + ".name");
    if (models[i]["checked"])
      model.checked = context.Bool(models[i]["checked"], field + ".checked");
    if (models[i]["overlay"])
      model.overlay = ReadOverlay(models[i]["overlay"], context, path, field + ".overlay");
    config.models.push_back(model);
  }

  YamlSection(context.Require(root, "", "depth"), context, "depth", KeysOf(kDepthFields),
              resolved["depth"])
      .Read(kDepthFields, &config);

  const YamlSection captures(context.Require(root, "", "captures"), context, "captures",
                             KeysOf(kCaptureFields, {"configs"}), resolved["captures"]);
  captures.Read(kCaptureFields, &config);
  const YAML::Node capture_list = context.Require(root["captures"], "captures", "configs");
  if (!capture_list.IsSequence())
    context.Fail("captures.configs", "a list of sim configs", capture_list);
  for (size_t i = 0; i < capture_list.size(); ++i)
    config.captures.push_back(
        ResolveConfigPath(path, context.String(capture_list[i], "captures.configs")));

  const YamlSection laser(context.Require(root, "", "laser"), context, "laser",
                          KeysOf(kLaserFields, {"crenel_anchor", "sigma_anchor"}),
                          resolved["laser"]);
  laser.Read(kLaserFields, &config);
  YamlSection(context.Require(root["laser"], "laser", "crenel_anchor"), context,
              "laser.crenel_anchor", KeysOf(kCrenelAnchorFields), resolved["crenel_anchor"])
      .Read(kCrenelAnchorFields, &config);
  YamlSection(context.Require(root["laser"], "laser", "sigma_anchor"), context,
              "laser.sigma_anchor", KeysOf(kSigmaAnchorFields), resolved["sigma_anchor"])
      .Read(kSigmaAnchorFields, &config);
  config.sigma_anchor = ResolveConfigPath(path, config.sigma_anchor);
  if (!(config.sigma_anchor_to > config.sigma_anchor_from))
    context.Fail("laser.sigma_anchor.to", "expected more than from");
  if (!(config.crenel_anchor_range > 0.3 && config.crenel_anchor_amplitude > 0 &&
        config.crenel_anchor_incidence_deg >= 0 && config.crenel_anchor_incidence_deg < 70))
    context.Fail("laser.crenel_anchor",
                 "expected range > 0.3 m, amplitude > 0, incidence 0..70 deg");
  if (!(config.dropout_range > 0.3)) context.Fail("laser.dropout_range", "expected > 0.3 m");
  if (!std::is_sorted(config.dropout_incidences_deg.begin(), config.dropout_incidences_deg.end()))
    context.Fail("laser.dropout_incidences_deg", "expected increasing values");
  if (!(config.dropout_onset_fraction > 0 && config.dropout_onset_fraction < 1))
    context.Fail("laser.dropout_onset_fraction", "expected a fraction in (0, 1)");

  const YAML::Node tolerances = context.Require(root, "", "tolerances");
  if (!tolerances.IsMap())
    context.Fail("tolerances", "a map property: |ratio - 1| allowed", tolerances);
  for (const auto& entry : tolerances) {
    const std::string key = context.Key(entry.first, "tolerances");
    const double value = context.FiniteDouble(entry.second, "tolerances." + key);
    if (!(value > 0 && value < 10))
      context.Fail("tolerances." + key, "expected 0 < tolerance < 10");
    config.tolerances[key] = value;
  }
  return config;
}

}  // namespace lkcalib
