// The sensor report's config, `lkcalib-sensors/1` (experiments/sensors.yaml): the sim
// config whose sensors are tested, the models (overlays) to test, the scenes of each
// measurement and the tolerances of the checked properties. Read strictly: an
// InputError names the file and the field.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace lkcalib {

struct SensorReportModel {
  std::string name;
  bool checked = true;
  YAML::Node overlay;  // merged over every sim config of the report
};

struct SensorReportConfig {
  std::string path;
  std::string simulate;  // the sim config whose sensors are tested
  std::uint64_t seed = 1;
  std::vector<SensorReportModel> models;
  std::vector<double> depth_distances, depth_incidences_deg;
  int window_px = 60;
  std::vector<std::string> captures;
  int erosion_px = 4;
  std::vector<double> laser_ranges;
  int scans = 200;
  std::vector<double> crenel_ranges, crenel_incidences_deg;
  double crenel_anchor_range = 2.0, crenel_anchor_incidence_deg = 30.0;
  double crenel_anchor_amplitude = 0.0576;
  double dropout_range = 2.0;
  std::vector<double> dropout_incidences_deg;
  double dropout_onset_fraction = 0.05;
  double dropout_anchor_deg = 30.0;
  // The laser's random error measured on a real recording: a `lkcalib laser-noise`
  // ranges.csv (relative to the config), its intervals within [from, to] m checked, and
  // the recording it measured, named in every row.
  std::string sigma_anchor;
  double sigma_anchor_from = 0.5, sigma_anchor_to = 3.0;
  std::string sigma_anchor_source;
  std::map<std::string, double> tolerances;
};

SensorReportConfig ReadSensorReportConfig(const std::string& path);

}  // namespace lkcalib
