// `lkcalib experiment experiments/sensors.yaml --out results/sensors`: every sensor model
// of the simulator set against the measurement that anchors it (docs/sensors.md), on scenes
// made for it, rendered in memory with the simulator's own code:
//   Kinect random error: a plain wall and a tilted plane at 0.8-4 m against Khoshelham &
//     Oude Elberink (2012), sigma_z = 1.425e-3 z^2, and Nguyen, Izadi & Lovell (2012);
//     the paper's chessboard and modified captures pose by pose (1.4826 MAD of the depth
//     error on the target, eroded by a few pixels, against the same anchor);
//   laser random error against range on a white wall;
//   the crenel amplitude (black minus white range bias on the chessboard) against
//     incidence and range, with the paper's 5.76 cm (Figure 4);
//   the dropout rate on the chessboard against incidence, with the paper's onset (~30 deg).
// Writes sensor_fidelity.csv (sensor,property,condition,model,anchor,ratio,source), the
// curves behind the figures (scripts/plot_sensors.py), a README and run.yaml.
#pragma once

#include <string>
#include <vector>

namespace lkcalib {

struct FidelityRow {
  std::string sensor;     // "kinect", "kinect_simkinect", "laser"
  std::string property;   // "depth_sigma", "depth_sigma_capture", ...
  std::string condition;  // the scene, e.g. "plane 45 deg, z 2.00 m"
  double model = 0.0;     // what the simulated sensor gives (SI units)
  double anchor = 0.0;    // what the source measured
  double ratio = 0.0;     // model / anchor
  std::string source;
  bool checked = false;    // a property of a model that must hold its tolerance
  double tolerance = 0.0;  // |ratio - 1| allowed when checked
  bool Holds() const;
};

struct SensorReport {
  std::vector<FidelityRow> rows;
  std::string fidelity_csv;  // sensor_fidelity.csv
  std::string depth_csv;     // depth_sigma.csv: the curves of the depth figure
  std::string laser_csv;     // laser_sigma.csv
  std::string crenel_csv;    // crenels.csv
  std::string dropout_csv;   // dropouts.csv
  std::string readme;        // README.md
  std::string run_yaml;      // run.yaml (resolved config, versions)
};

// True when the file at `path` is a sensor report config (format lkcalib-sensors/1).
bool IsSensorReportConfig(const std::string& path);

// Renders every scene of the config and measures; InputError on a bad config.
SensorReport BuildSensorReport(const std::string& config_path, const std::string& command);

// BuildSensorReport, then the files into out_folder (created); returns the report.
SensorReport RunSensorReport(const std::string& config_path, const std::string& out_folder);

}  // namespace lkcalib
