#include "lkcalib/io/calibration.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/io/geometry_yaml.h"
#include "lkcalib/io/yaml_fields.h"

namespace lkcalib {
namespace {

CalibrationFile ParseRoot(const YAML::Node& root, const std::string& source) {
  const YamlContext context(source, "");
  if (!root.IsMap()) context.Fail("", "a YAML map (lkcalib-calibration/1)", root);
  const std::string format = context.String(context.Require(root, "", "format"), "format");
  if (format != "lkcalib-calibration/1") {
    context.Fail("format", "expected 'lkcalib-calibration/1', got '" + format + "'");
  }
  const YAML::Node methods = context.Require(root, "", "methods");
  if (!methods.IsMap() || methods.size() == 0) {
    context.Fail("methods", "a map of at least one method", methods);
  }
  CalibrationFile file;
  file.path = source;
  if (root["parent_frame"]) {
    file.parent_frame = context.String(root["parent_frame"], "parent_frame");
    if (file.parent_frame != "depth" && file.parent_frame != "camera")
      context.Fail("parent_frame", "expected 'depth' or 'camera', got '" + file.parent_frame + "'");
  }
  for (const auto& entry : methods) {
    CalibratedMethod method;
    method.name = context.String(entry.first, "methods");
    const std::string field = "methods." + method.name;
    const YAML::Node node = entry.second;
    if (!node.IsMap()) context.Fail(field, "a map with R and t", node);
    method.depth_from_laser = ParseTransform(node, context, field);
    if (node["covariance"]) {
      const std::vector<double> values =
          context.FiniteVector(node["covariance"], field + ".covariance", 36);
      method.covariance =
          Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(values.data());
    }
    if (node["depth_correction"]) {
      const std::string unit_field = field + ".depth_correction";
      const YAML::Node unit = node["depth_correction"];
      if (!unit.IsMap()) context.Fail(unit_field, "a map {scale, disparity_offset_px, ...}", unit);
      DepthCorrection correction;
      correction.scale =
          context.FiniteDouble(context.Require(unit, unit_field, "scale"), unit_field + ".scale");
      correction.disparity_offset_px =
          context.FiniteDouble(context.Require(unit, unit_field, "disparity_offset_px"),
                               unit_field + ".disparity_offset_px");
      method.baseline_focal = context.FiniteDouble(
          context.Require(unit, unit_field, "baseline_focal"), unit_field + ".baseline_focal");
      if (!(correction.scale > 0.5 && correction.scale < 2.0)) {
        context.Fail(unit_field + ".scale", "a focal scale between 0.5 and 2", unit["scale"]);
      }
      if (!(method.baseline_focal > 0)) {
        context.Fail(unit_field + ".baseline_focal", "a positive b fx (m px)",
                     unit["baseline_focal"]);
      }
      if (unit["determined"]) {
        method.depth_correction_determined =
            context.Bool(unit["determined"], unit_field + ".determined");
      }
      method.depth_correction = correction;
    }
    file.methods.push_back(std::move(method));
  }
  return file;
}

}  // namespace

void CalibrationFile::RequireDepthFrame(const std::string& use) const {
  if (parent_frame == "depth") return;
  throw InputError(path + ": parent_frame: expected depth (depth_from_laser) for " + use +
                   ", got " + parent_frame + " (" + parent_frame + "_from_laser)");
}

const CalibratedMethod& CalibrationFile::Method(const std::string& method,
                                                const std::string& field) const {
  std::string names;
  for (const CalibratedMethod& m : methods) {
    if (m.name == method) return m;
    names += (names.empty() ? "" : ", ") + m.name;
  }
  throw InputError(path + ": methods: " + field + " asked for method '" + method +
                   "', the file has " + names);
}

CalibrationFile ParseCalibration(const std::string& text, const std::string& source) {
  return ParseRoot(LoadYamlString(text, source), source);
}

CalibrationFile ReadCalibration(const std::string& path) {
  return ParseRoot(LoadYamlFile(path), path);
}

}  // namespace lkcalib
