// The measuring half of the sensor report (sensor_report.h): scenes made for each
// property, rendered in memory by the simulator's own sensor models, and the property
// measured on them beside the published value that anchors it (docs/sensors.md):
//   MeasureDepthScenes: the Kinect's random depth error on a wall and tilted planes;
//   MeasureCaptures: the same on the paper's chessboard and modified-target captures;
//   MeasureLaser: the laser's random error, crenel amplitude and dropout rate.
// Each adds rows to a FidelityRows and the curves behind the figures to its streams.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "lkcalib/experiment/sensor_report.h"
#include "lkcalib/experiment/sensor_report_config.h"
#include "sim/simulator.h"

namespace lkcalib {

struct FidelityRows {
  std::vector<FidelityRow> rows;
  const SensorReportConfig* config = nullptr;
  void Add(const std::string& sensor, bool checked, const std::string& property,
           const std::string& condition, double model, double anchor, const std::string& source) {
    FidelityRow row;
    row.sensor = sensor;
    row.property = property;
    row.condition = condition;
    row.model = model;
    row.anchor = anchor;
    row.ratio = anchor != 0 ? model / anchor : 0.0;
    row.source = source;
    const auto tolerance = config->tolerances.find(property);
    row.checked = checked && tolerance != config->tolerances.end();
    row.tolerance = tolerance != config->tolerances.end() ? tolerance->second : 0.0;
    rows.push_back(row);
  }
};

void MeasureDepthScenes(const SensorReportConfig& config, const SensorReportModel& model,
                        const sim::DepthCameraConfig& camera, FidelityRows* rows,
                        std::ostringstream* curves);

void MeasureCaptures(const SensorReportConfig& config, const SensorReportModel& model,
                     FidelityRows* rows, std::ostringstream* curves);

void MeasureLaser(const SensorReportConfig& config, const sim::SimulationConfig& base,
                  FidelityRows* rows, std::ostringstream* sigma_curve,
                  std::ostringstream* crenel_curve, std::ostringstream* dropout_curve);

}  // namespace lkcalib
