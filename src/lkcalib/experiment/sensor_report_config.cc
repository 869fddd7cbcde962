#include "lkcalib/experiment/sensor_report_config.h"

#include "lkcalib/common/format.h"
#include "lkcalib/experiment/config.h"
#include "lkcalib/io/yaml_fields.h"

namespace lkcalib {
namespace {

std::vector<double> PositiveList(const YamlContext& context, const YAML::Node& map,
                                 const std::string& section, const std::string& key, double minimum,
                                 double maximum) {
  const std::string field = section + "." + key;
  std::vector<double> values = context.FiniteVector(context.Require(map, section, key), field, -1);
  if (values.empty()) context.Fail(field, "a non-empty list of numbers");
  for (double v : values) {
    if (v < minimum || v > maximum) {
      context.Fail(field, "values in [" + Fixed(minimum, 2) + ", " + Fixed(maximum, 2) + "], got " +
                              RoundTrip(v));
    }
  }
  return values;
}

}  // namespace

SensorReportConfig ReadSensorReportConfig(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  const YamlContext context(path, "");
  RequireKnownKeys(
      root, context, "",
      {"format", "simulate", "seed", "models", "depth", "captures", "laser", "tolerances"});
  const std::string format = context.String(context.Require(root, "", "format"), "format");
  if (format != "lkcalib-sensors/1")
    context.Fail("format", "expected 'lkcalib-sensors/1', got '" + format + "'");
  SensorReportConfig config;
  config.path = path;
  config.simulate =
      ResolveConfigPath(path, context.String(context.Require(root, "", "simulate"), "simulate"));
  const int seed = context.Integer(context.Require(root, "", "seed"), "seed");
  if (seed < 0) context.Fail("seed", "expected >= 0");
  config.seed = static_cast<std::uint64_t>(seed);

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

  const YAML::Node depth = context.Require(root, "", "depth");
  RequireKnownKeys(depth, context, "depth", {"distances", "incidences_deg", "window_px"});
  config.depth_distances = PositiveList(context, depth, "depth", "distances", 0.3, 10.0);
  config.depth_incidences_deg = PositiveList(context, depth, "depth", "incidences_deg", 0.0, 70.0);
  config.window_px =
      context.Integer(context.Require(depth, "depth", "window_px"), "depth.window_px");
  if (config.window_px < 4 || config.window_px > 200)
    context.Fail("depth.window_px", "expected 4..200");

  const YAML::Node captures = context.Require(root, "", "captures");
  RequireKnownKeys(captures, context, "captures", {"configs", "erosion_px"});
  const YAML::Node capture_list = context.Require(captures, "captures", "configs");
  if (!capture_list.IsSequence())
    context.Fail("captures.configs", "a list of sim configs", capture_list);
  for (size_t i = 0; i < capture_list.size(); ++i)
    config.captures.push_back(
        ResolveConfigPath(path, context.String(capture_list[i], "captures.configs")));
  config.erosion_px =
      context.Integer(context.Require(captures, "captures", "erosion_px"), "captures.erosion_px");
  if (config.erosion_px < 0 || config.erosion_px > 50)
    context.Fail("captures.erosion_px", "expected 0..50");

  const YAML::Node laser = context.Require(root, "", "laser");
  RequireKnownKeys(
      laser, context, "laser",
      {"ranges", "scans", "crenel_ranges", "crenel_incidences_deg", "crenel_anchor",
       "dropout_range", "dropout_incidences_deg", "dropout_onset_fraction", "dropout_anchor_deg"});
  config.laser_ranges = PositiveList(context, laser, "laser", "ranges", 0.05, 30.0);
  config.scans = context.Integer(context.Require(laser, "laser", "scans"), "laser.scans");
  if (config.scans < 10 || config.scans > 100000)
    context.Fail("laser.scans", "expected 10..100000");
  config.crenel_ranges = PositiveList(context, laser, "laser", "crenel_ranges", 0.3, 10.0);
  config.crenel_incidences_deg =
      PositiveList(context, laser, "laser", "crenel_incidences_deg", 0.0, 70.0);
  const YAML::Node anchor = context.Require(laser, "laser", "crenel_anchor");
  RequireKnownKeys(anchor, context, "laser.crenel_anchor", {"range", "incidence_deg", "amplitude"});
  config.crenel_anchor_range = context.FiniteDouble(
      context.Require(anchor, "laser.crenel_anchor", "range"), "laser.crenel_anchor.range");
  config.crenel_anchor_incidence_deg =
      context.FiniteDouble(context.Require(anchor, "laser.crenel_anchor", "incidence_deg"),
                           "laser.crenel_anchor.incidence_deg");
  config.crenel_anchor_amplitude = context.FiniteDouble(
      context.Require(anchor, "laser.crenel_anchor", "amplitude"), "laser.crenel_anchor.amplitude");
  if (!(config.crenel_anchor_range > 0.3 && config.crenel_anchor_amplitude > 0 &&
        config.crenel_anchor_incidence_deg >= 0 && config.crenel_anchor_incidence_deg < 70))
    context.Fail("laser.crenel_anchor",
                 "expected range > 0.3 m, amplitude > 0, incidence 0..70 deg");
  config.dropout_range =
      context.FiniteDouble(context.Require(laser, "laser", "dropout_range"), "laser.dropout_range");
  if (!(config.dropout_range > 0.3)) context.Fail("laser.dropout_range", "expected > 0.3 m");
  config.dropout_incidences_deg =
      PositiveList(context, laser, "laser", "dropout_incidences_deg", 0.0, 80.0);
  if (!std::is_sorted(config.dropout_incidences_deg.begin(), config.dropout_incidences_deg.end()))
    context.Fail("laser.dropout_incidences_deg", "expected increasing values");
  config.dropout_onset_fraction = context.FiniteDouble(
      context.Require(laser, "laser", "dropout_onset_fraction"), "laser.dropout_onset_fraction");
  if (!(config.dropout_onset_fraction > 0 && config.dropout_onset_fraction < 1))
    context.Fail("laser.dropout_onset_fraction", "expected a fraction in (0, 1)");
  config.dropout_anchor_deg = context.FiniteDouble(
      context.Require(laser, "laser", "dropout_anchor_deg"), "laser.dropout_anchor_deg");

  const YAML::Node tolerances = context.Require(root, "", "tolerances");
  if (!tolerances.IsMap())
    context.Fail("tolerances", "a map property: |ratio - 1| allowed", tolerances);
  for (const auto& entry : tolerances) {
    const std::string key = entry.first.as<std::string>();
    const double value = context.FiniteDouble(entry.second, "tolerances." + key);
    if (!(value > 0 && value < 10))
      context.Fail("tolerances." + key, "expected 0 < tolerance < 10");
    config.tolerances[key] = value;
  }
  return config;
}

}  // namespace lkcalib
