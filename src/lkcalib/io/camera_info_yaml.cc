#include "lkcalib/io/camera_info_yaml.h"

#include <sstream>
#include <vector>

#include "lkcalib/common/format.h"
#include "lkcalib/io/read_file.h"
#include "lkcalib/io/yaml_fields.h"

namespace lkcalib {
namespace {

// A {rows, cols, data} matrix; `rows` x `cols` when they are given (> 0), any size else.
std::vector<double> ParseMatrix(const YAML::Node& root, const YamlContext& context, const char* key,
                                int rows, int cols) {
  const YAML::Node node = context.Require(root, "", key);
  if (!node.IsMap()) context.Fail(key, "a map {rows, cols, data}", node);
  const std::string field = key;
  const int got_rows = context.Integer(context.Require(node, field, "rows"), field + ".rows");
  const int got_cols = context.Integer(context.Require(node, field, "cols"), field + ".cols");
  if ((rows > 0 && got_rows != rows) || (cols > 0 && got_cols != cols) || got_rows < 0 ||
      got_cols < 0) {
    context.Fail(field, "expected " + (rows > 0 ? std::to_string(rows) : std::string("n")) + " x " +
                            (cols > 0 ? std::to_string(cols) : std::string("n")) + ", got " +
                            std::to_string(got_rows) + " x " + std::to_string(got_cols));
  }
  return context.FiniteVector(context.Require(node, field, "data"), field + ".data",
                              got_rows * got_cols);
}

std::string Row(const double* values, int count) {
  std::string text;
  for (int k = 0; k < count; ++k) text += (k ? ", " : "") + RoundTrip(values[k]);
  return text;
}

}  // namespace

CameraInfoFile ParseCameraInfoYaml(const std::string& text, const std::string& source) {
  const YAML::Node root = LoadYamlMap(text, source, "a camera_info map");
  const YamlContext context(source, "");
  CameraInfoFile info;
  if (root["camera_name"]) info.camera_name = context.String(root["camera_name"], "camera_name");
  PinholeCamera& camera = info.camera;
  camera.width = context.Integer(context.Require(root, "", "image_width"), "image_width");
  camera.height = context.Integer(context.Require(root, "", "image_height"), "image_height");

  const std::vector<double> k = ParseMatrix(root, context, "camera_matrix", 3, 3);
  if (k[1] != 0.0) context.Fail("camera_matrix", "expected no skew (data[1] = 0)");
  if (k[3] != 0.0 || k[6] != 0.0 || k[7] != 0.0 || k[8] != 1.0)
    context.Fail("camera_matrix", "expected [fx 0 cx; 0 fy cy; 0 0 1]");
  camera.fx = k[0];
  camera.cx = k[2];
  camera.fy = k[4];
  camera.cy = k[5];

  std::string model = "plumb_bob";  // camera_calibration_parsers' default
  if (root["distortion_model"])
    model = context.String(root["distortion_model"], "distortion_model");
  const std::optional<LensDistortion> distortion = ParseLensDistortion(model);
  if (!distortion) {
    context.Fail("distortion_model",
                 "expected plumb_bob, equidistant or none (what lkcalib's camera model holds), "
                 "got '" +
                     model + "'");
  }
  camera.distortion = *distortion;
  const std::vector<double> d = ParseMatrix(root, context, "distortion_coefficients", 0, 0);
  if (camera.distortion == LensDistortion::kNone) {
    for (const double c : d) {
      if (c != 0.0) context.Fail("distortion_coefficients", "expected zeros for none");
    }
  } else {
    const bool fisheye = camera.distortion == LensDistortion::kEquidistant;
    const size_t count = CoefficientCount(camera.distortion);
    if (d.size() > count || (fisheye && d.size() != count)) {
      context.Fail("distortion_coefficients",
                   std::string("expected ") +
                       (fisheye ? "exactly 4 (k1..k4)" : "at most 5 (k1 k2 p1 p2 k3)") + " for " +
                       model + ", got " + std::to_string(d.size()));
    }
    std::copy(d.begin(), d.end(), camera.coefficients.begin());
  }

  if (root["rectification_matrix"]) {
    const std::vector<double> r = ParseMatrix(root, context, "rectification_matrix", 3, 3);
    std::copy(r.begin(), r.end(), info.rectification.begin());
  }
  info.projection = {camera.fx, 0, camera.cx, 0, 0, camera.fy, camera.cy, 0, 0, 0, 1, 0};
  if (root["projection_matrix"]) {
    const std::vector<double> p = ParseMatrix(root, context, "projection_matrix", 3, 4);
    std::copy(p.begin(), p.end(), info.projection.begin());
  }
  std::string error;
  if (!camera.Check(&error)) context.Fail("camera_matrix", error);
  return info;
}

CameraInfoFile ReadCameraInfoYaml(const std::string& path) {
  return ParseCameraInfoYaml(ReadWholeFile(path, "camera_info YAML"), path);
}

std::string FormatCameraInfoYaml(const std::string& camera_name, const PinholeCamera& camera) {
  const double k[9] = {camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1};
  const double r[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const double p[12] = {camera.fx, 0, camera.cx, 0, 0, camera.fy, camera.cy, 0, 0, 0, 1, 0};
  // No distortion is written as camera_calibration writes it: plumb_bob, all zero.
  const LensDistortion model = camera.distortion == LensDistortion::kNone
                                   ? LensDistortion::kBrownConrady
                                   : camera.distortion;
  const int count = CoefficientCount(model);
  std::ostringstream out;
  out << "image_width: " << camera.width << "\n"
      << "image_height: " << camera.height << "\n"
      << "camera_name: " << camera_name << "\n"
      << "camera_matrix:\n  rows: 3\n  cols: 3\n  data: [" << Row(k, 9) << "]\n"
      << "distortion_model: " << ToString(model) << "\n"
      << "distortion_coefficients:\n  rows: 1\n  cols: " << count << "\n  data: ["
      << Row(camera.coefficients.data(), count) << "]\n"
      << "rectification_matrix:\n  rows: 3\n  cols: 3\n  data: [" << Row(r, 9) << "]\n"
      << "projection_matrix:\n  rows: 3\n  cols: 4\n  data: [" << Row(p, 12) << "]\n";
  return out.str();
}

}  // namespace lkcalib
