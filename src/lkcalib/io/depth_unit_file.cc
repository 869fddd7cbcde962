#include "lkcalib/io/depth_unit_file.h"

#include <cctype>
#include <cmath>
#include <cstring>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/common/format.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/geometry_yaml.h"
#include "lkcalib/io/read_file.h"
#include "lkcalib/io/yaml_fields.h"

namespace lkcalib {
namespace {

std::string FolderOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

std::string BaseName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// An OpenCV FileStorage YAML opens with a directive yaml-cpp does not take (`%YAML:1.0`);
// the reference reader accepts it and `%YAML 1.0`, with or without a `---` after it.
std::string WithoutOpenCvDirective(const std::string& text) {
  if (text.rfind("%YAML", 0) != 0) return text;
  const size_t end = text.find('\n');
  return end == std::string::npos ? std::string() : text.substr(end + 1);
}

// An `!!opencv-matrix` {rows, cols, dt, data} (the tag itself is not required: OpenCV
// reads the map by its keys), data exactly rows x cols finite numbers.
struct Matrix {
  int rows = 0, cols = 0;
  std::vector<double> data;
};

Matrix ParseMatrix(const YAML::Node& node, const YamlContext& context, const std::string& field,
                   int rows, int cols) {
  if (!node.IsMap()) context.Fail(field, "an opencv-matrix {rows, cols, dt, data}", node);
  RequireKnownKeys(node, context, field, {"rows", "cols", "dt", "data"});
  Matrix m;
  m.rows = context.Integer(context.Require(node, field, "rows"), field + ".rows");
  m.cols = context.Integer(context.Require(node, field, "cols"), field + ".cols");
  const std::string dt = context.String(context.Require(node, field, "dt"), field + ".dt");
  if (dt != "f" && dt != "d")
    context.Fail(field + ".dt",
                 "expected f or d (one channel of float or double), got '" + dt + "'");
  if ((rows > 0 && m.rows != rows) || (cols > 0 && m.cols != cols) || m.rows <= 0 || m.cols <= 0 ||
      m.rows > 16384 || m.cols > 16384) {
    std::string shape = rows > 0 ? std::to_string(rows) : "r";
    shape += " x " + (cols > 0 ? std::to_string(cols) : std::string("c"));
    context.Fail(field, "expected a " + shape + " matrix, got " + std::to_string(m.rows) + " x " +
                            std::to_string(m.cols));
  }
  const YAML::Node data = context.Require(node, field, "data");
  const size_t count = static_cast<size_t>(m.rows) * static_cast<size_t>(m.cols);
  if (!data.IsSequence() || data.size() != count)
    context.Fail(field + ".data", "a list of rows x cols = " + std::to_string(count) + " numbers",
                 data);
  m.data.reserve(count);
  for (size_t i = 0; i < count; ++i) {
    const YAML::Node value = data[i];
    double x = NAN;
    if (!value.IsScalar() || !YAML::convert<double>::decode(value, x) || !std::isfinite(x))
      context.Fail(field + ".data[" + std::to_string(i) + "]", "a finite number", value);
    m.data.push_back(x);
  }
  return m;
}

PinholeCamera ParseToolboxCamera(const YAML::Node& root, const YamlContext& context,
                                 const std::string& k_key, const std::string& kc_key, int width,
                                 int height) {
  const Matrix k = ParseMatrix(context.Require(root, "", k_key), context, k_key, 3, 3);
  const Matrix kc = ParseMatrix(context.Require(root, "", kc_key), context, kc_key, 1, 5);
  if (k.data[1] != 0 || k.data[3] != 0 || k.data[6] != 0 || k.data[7] != 0 || k.data[8] != 1)
    context.Fail(k_key, "expected [fx 0 cx; 0 fy cy; 0 0 1] (no skew)");
  PinholeCamera camera;
  camera.width = width;
  camera.height = height;
  camera.fx = k.data[0];
  camera.fy = k.data[4];
  camera.cx = k.data[2];
  camera.cy = k.data[5];
  camera.distortion = LensDistortion::kBrownConrady;
  for (int i = 0; i < 5; ++i) camera.coefficients[i] = kc.data[i];
  std::string error;
  if (!camera.Check(&error)) context.Fail(k_key, error);
  return camera;
}

void ParseOwnCamera(const YAML::Node& node, const YamlContext& context, PinholeCamera* camera) {
  if (!node.IsMap()) context.Fail("camera", "a map {width, height, fx, fy, cx, cy, ...}", node);
  RequireKnownKeys(node, context, "camera",
                   {"width", "height", "fx", "fy", "cx", "cy", "distortion", "coefficients"});
  camera->width = context.Integer(context.Require(node, "camera", "width"), "camera.width");
  camera->height = context.Integer(context.Require(node, "camera", "height"), "camera.height");
  camera->fx = context.FiniteDouble(context.Require(node, "camera", "fx"), "camera.fx");
  camera->fy = context.FiniteDouble(context.Require(node, "camera", "fy"), "camera.fy");
  camera->cx = context.FiniteDouble(context.Require(node, "camera", "cx"), "camera.cx");
  camera->cy = context.FiniteDouble(context.Require(node, "camera", "cy"), "camera.cy");
  camera->distortion = LensDistortion::kNone;
  ParseLensDistortionKeys(node, context, "camera", camera);
  std::string error;
  if (!camera->Check(&error)) context.Fail("camera", error);
}

std::optional<double> OptionalSigma(const YAML::Node& node, const YamlContext& context,
                                    const char* key) {
  if (!node[key]) return std::nullopt;
  const double sigma = context.FiniteDouble(node[key], std::string("sigmas.") + key);
  if (!(sigma >= 0)) context.Fail(std::string("sigmas.") + key, "expected a 1-sigma >= 0");
  return sigma;
}

DepthUnit ParseOwnFormat(const YAML::Node& root, const YamlContext& context,
                         const std::string& source) {
  RequireKnownKeys(root, context, "",
                   {"format", "source", "camera", "disparity", "disparity_distortion", "sigmas"});
  DepthUnit unit;
  if (root["source"]) unit.source = context.String(root["source"], "source");
  ParseOwnCamera(context.Require(root, "", "camera"), context, &unit.camera);
  const YAML::Node disparity = context.Require(root, "", "disparity");
  if (!disparity.IsMap()) context.Fail("disparity", "a map {c0, c1}", disparity);
  RequireKnownKeys(disparity, context, "disparity", {"c0", "c1"});
  unit.c0 = context.FiniteDouble(context.Require(disparity, "disparity", "c0"), "disparity.c0");
  unit.c1 = context.FiniteDouble(context.Require(disparity, "disparity", "c1"), "disparity.c1");
  if (const YAML::Node map = root["disparity_distortion"]) {
    if (!map.IsMap()) context.Fail("disparity_distortion", "a map {map, alpha}", map);
    RequireKnownKeys(map, context, "disparity_distortion", {"map", "alpha"});
    DisparityDistortion distortion;
    distortion.width = unit.camera.width;
    distortion.height = unit.camera.height;
    const std::vector<double> alpha = context.FiniteVector(
        context.Require(map, "disparity_distortion", "alpha"), "disparity_distortion.alpha", 2);
    distortion.alpha0 = alpha[0];
    distortion.alpha1 = alpha[1];
    const std::string file = context.String(context.Require(map, "disparity_distortion", "map"),
                                            "disparity_distortion.map");
    if (file.empty() || file[0] == '/' || file.find("..") != std::string::npos)
      context.Fail("disparity_distortion.map",
                   "expected a file name beside this file, got '" + file + "'");
    distortion.beta = ReadPfm(FolderOf(source) + file, distortion.width, distortion.height);
    unit.distortion = std::move(distortion);
  }
  if (const YAML::Node sigmas = root["sigmas"]) {
    if (!sigmas.IsMap()) context.Fail("sigmas", "a map of 1-sigmas", sigmas);
    RequireKnownKeys(sigmas, context, "sigmas", {"fx", "fy", "cx", "cy", "c0", "c1"});
    unit.sigmas.fx = OptionalSigma(sigmas, context, "fx");
    unit.sigmas.fy = OptionalSigma(sigmas, context, "fy");
    unit.sigmas.cx = OptionalSigma(sigmas, context, "cx");
    unit.sigmas.cy = OptionalSigma(sigmas, context, "cy");
    unit.sigmas.c0 = OptionalSigma(sigmas, context, "c0");
    unit.sigmas.c1 = OptionalSigma(sigmas, context, "c1");
  }
  std::string error;
  if (!unit.Check(&error)) context.Fail("", error);
  return unit;
}

KinectToolboxCalibration ParseToolboxRoot(const YAML::Node& root, const YamlContext& context,
                                          const std::string& source) {
  KinectToolboxCalibration result;
  DepthUnit& unit = result.depth;
  unit.source = "Kinect calibration toolbox (Herrera et al.): " + BaseName(source);
  // The depth image's size is the map's (640 x 480 without one, libfreenect's).
  int width = 640, height = 480;
  std::optional<Matrix> beta;
  if (root["dc_beta"]) {
    beta = ParseMatrix(root["dc_beta"], context, "dc_beta", -1, -1);
    width = beta->cols;
    height = beta->rows;
  }
  if (root["dK"]) {
    unit.camera = ParseToolboxCamera(root, context, "dK", "dkc", width, height);
  } else {
    // A file of the disparity model alone (the toolbox's distortion-only results): the
    // nominal Kinect pinhole, said in the source.
    unit.camera = PinholeCamera();
    unit.camera.width = width;
    unit.camera.height = height;
    unit.source += " (no dK: the nominal Kinect pinhole 575.8157, (314.5, 235.5))";
    result.intrinsics_in_file = false;
  }
  const Matrix dc = ParseMatrix(context.Require(root, "", "dc"), context, "dc", 1, 2);
  unit.c0 = dc.data[0];
  unit.c1 = dc.data[1];
  if (beta) {
    const Matrix alpha =
        ParseMatrix(context.Require(root, "", "dc_alpha"), context, "dc_alpha", 1, 2);
    DisparityDistortion distortion;
    distortion.width = width;
    distortion.height = height;
    distortion.alpha0 = alpha.data[0];
    distortion.alpha1 = alpha.data[1];
    distortion.beta.reserve(beta->data.size());
    for (double b : beta->data) {
      const bool unknown = b == 1.0;
      result.unknown_map_pixels += unknown ? 1 : 0;
      distortion.beta.push_back(unknown ? NAN : static_cast<float>(b));
    }
    unit.distortion = std::move(distortion);
  }
  // err_* are 3 sigma (the toolbox's calib_stats).
  if (root["err_dK"]) {
    const Matrix e = ParseMatrix(root["err_dK"], context, "err_dK", 3, 3);
    unit.sigmas.fx = e.data[0] / 3, unit.sigmas.fy = e.data[4] / 3;
    unit.sigmas.cx = e.data[2] / 3, unit.sigmas.cy = e.data[5] / 3;
  }
  if (root["err_dc"]) {
    const Matrix e = ParseMatrix(root["err_dc"], context, "err_dc", 1, 2);
    unit.sigmas.c0 = e.data[0] / 3, unit.sigmas.c1 = e.data[1] / 3;
  }
  std::string error;
  if (!unit.Check(&error)) context.Fail("dc", error);
  if (root["rK1"]) {
    const Matrix size = ParseMatrix(context.Require(root, "", "rsize1"), context, "rsize1", 1, -1);
    if (size.cols < 2 || size.data[0] != std::floor(size.data[0]) ||
        size.data[1] != std::floor(size.data[1]))
      context.Fail("rsize1", "expected [rows, cols, ...] of the colour image");
    result.color = ParseToolboxCamera(root, context, "rK1", "rkc1", static_cast<int>(size.data[1]),
                                      static_cast<int>(size.data[0]));
  }
  if (root["dR"] || root["dt"]) {
    const Matrix r = ParseMatrix(context.Require(root, "", "dR"), context, "dR", 3, 3);
    const Matrix t = ParseMatrix(context.Require(root, "", "dt"), context, "dt", 3, 1);
    RigidTransform link;
    for (int i = 0; i < 9; ++i) link.rotation(i / 3, i % 3) = r.data[i];
    link.translation = Eigen::Vector3d(t.data[0], t.data[1], t.data[2]);
    const double orthogonality =
        (link.rotation * link.rotation.transpose() - Eigen::Matrix3d::Identity()).norm();
    if (!(orthogonality < 1e-4) || !(link.rotation.determinant() > 0))
      context.Fail("dR", "expected a rotation matrix (orthonormal to 1e-4, determinant +1)");
    // The file has six digits: the nearest rotation.
    link.rotation = ProjectToRotation(link.rotation);
    result.camera_from_depth = link;
  }
  if (root["err_dR"]) {
    const Matrix e = ParseMatrix(root["err_dR"], context, "err_dR", 1, 3);
    result.rotation_sigma = std::array<double, 3>{e.data[0] / 3, e.data[1] / 3, e.data[2] / 3};
  }
  if (root["err_dt"]) {
    const Matrix e = ParseMatrix(root["err_dt"], context, "err_dt", -1, -1);
    if (e.data.size() != 3) context.Fail("err_dt", "expected 3 values");
    result.translation_sigma = std::array<double, 3>{e.data[0] / 3, e.data[1] / 3, e.data[2] / 3};
  }
  return result;
}

}  // namespace

KinectToolboxCalibration ParseKinectToolboxYaml(const std::string& text,
                                                const std::string& source) {
  const YAML::Node root =
      LoadYamlMap(WithoutOpenCvDirective(text), source, "the toolbox's calibration (dK, dc, ...)");
  return ParseToolboxRoot(root, YamlContext(source, ""), source);
}

DepthUnit ReadDepthUnitOfPlanes(const std::string& unit_path, const CorrespondenceSet& planes,
                                const std::string& planes_path) {
  DepthUnit unit = ReadDepthUnit(unit_path);
  if (planes.depth_camera &&
      std::abs(planes.depth_camera->fx - unit.camera.fx) > 1e-6 * unit.camera.fx) {
    throw InputError(planes_path + ": depth_camera.fx: expected the unit's " +
                     Fixed(unit.camera.fx, 4) + " (" + unit_path + "), got " +
                     Fixed(planes.depth_camera->fx, 4) +
                     ": the planes were made with another unit");
  }
  return unit;
}

std::optional<KinectToolboxCalibration> ReadIfKinectToolboxYaml(const std::string& path) {
  const std::string text = ReadWholeFile(path, "the file");
  if (text.rfind("%YAML", 0) != 0) return std::nullopt;
  return ParseKinectToolboxYaml(text, path);
}

KinectToolboxCalibration ReadKinectToolboxYaml(const std::string& path) {
  return ParseKinectToolboxYaml(ReadWholeFile(path, "the toolbox's calibration"), path);
}

DepthUnit ParseDepthUnit(const std::string& text, const std::string& source) {
  const YAML::Node root = LoadYamlMap(WithoutOpenCvDirective(text), source,
                                      "a depth unit (lkcalib-depth-unit/1 or the toolbox's YAML)");
  const YamlContext context(source, "");
  if (root["format"]) {
    const std::string format = context.String(root["format"], "format");
    if (format != kDepthUnitFormat)
      context.Fail("format",
                   std::string("expected ") + kDepthUnitFormat + ", got '" + format + "'");
    return ParseOwnFormat(root, context, source);
  }
  if (root["dK"] || root["dc"]) return ParseToolboxRoot(root, context, source).depth;
  context.Fail("format", std::string("expected format: ") + kDepthUnitFormat +
                             ", or the Kinect toolbox's keys (dK, dkc, dc)");
}

DepthUnit ReadDepthUnit(const std::string& path) {
  return ParseDepthUnit(ReadWholeFile(path, "the depth unit"), path);
}

std::string FormatDepthUnit(const DepthUnit& unit, const std::string& map_file) {
  std::ostringstream out;
  const PinholeCamera& c = unit.camera;
  out << "format: " << kDepthUnitFormat << "\n";
  out << "# A depth camera's own calibration (datasets/README.md, \"The depth unit\"):\n";
  out << "# z = 1 / (c1 d_k + c0) m, d_k = d + beta(u, v) exp(alpha0 - alpha1 d), d the raw "
         "value\n";
  out << "source: \"" << unit.source << "\"\n";
  out << "camera: {width: " << c.width << ", height: " << c.height << ", fx: " << RoundTrip(c.fx)
      << ", fy: " << RoundTrip(c.fy) << ", cx: " << RoundTrip(c.cx) << ", cy: " << RoundTrip(c.cy)
      << FormatLensDistortionKeys(c) << "}\n";
  out << "disparity: {c0: " << RoundTrip(unit.c0) << ", c1: " << RoundTrip(unit.c1) << "}\n";
  if (unit.distortion) {
    out << "disparity_distortion: {map: " << map_file << ", alpha: ["
        << RoundTrip(unit.distortion->alpha0) << ", " << RoundTrip(unit.distortion->alpha1)
        << "]}\n";
  }
  const DepthUnitSigmas& s = unit.sigmas;
  std::string sigmas;
  auto add = [&sigmas](const char* key, const std::optional<double>& value) {
    if (value) sigmas += (sigmas.empty() ? "" : ", ") + std::string(key) + ": " + RoundTrip(*value);
  };
  add("fx", s.fx), add("fy", s.fy), add("cx", s.cx), add("cy", s.cy), add("c0", s.c0);
  add("c1", s.c1);
  if (!sigmas.empty()) out << "sigmas: {" << sigmas << "}   # 1-sigma\n";
  return out.str();
}

void WriteDepthUnit(const std::string& path, const DepthUnit& unit) {
  std::string map_file;
  if (unit.distortion) {
    std::string base = BaseName(path);
    const size_t dot = base.rfind('.');
    map_file = (dot == std::string::npos ? base : base.substr(0, dot)) + ".pfm";
    WriteFileAtomically(
        FolderOf(path) + map_file,
        FormatPfm(unit.distortion->beta, unit.distortion->width, unit.distortion->height));
  }
  WriteFileAtomically(path, FormatDepthUnit(unit, map_file));
}

std::vector<float> ParsePfm(const std::string& bytes, const std::string& source, int width,
                            int height) {
  // Header: "Pf" (one channel; "PF" is three), whitespace, width, height, scale, then one
  // whitespace byte and the raster.
  size_t at = 0;
  auto token = [&](const char* what) {
    while (at < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[at]))) ++at;
    const size_t start = at;
    while (at < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[at]))) ++at;
    if (start == at || at - start > 32)
      throw InputError(source + ": PFM header: expected " + std::string(what));
    return bytes.substr(start, at - start);
  };
  const std::string magic = token("Pf");
  if (magic != "Pf")
    throw InputError(source + ": PFM header: expected Pf (one channel of float32), got '" +
                     EscapeNonPrintable(magic) + "'");
  auto integer = [&](const char* what) {
    const std::string t = token(what);
    if (t.find_first_not_of("0123456789") != std::string::npos || t.size() > 6)
      throw InputError(source + ": PFM header: " + what + ": expected a positive integer, got '" +
                       EscapeNonPrintable(t) + "'");
    return std::stoi(t);
  };
  const int w = integer("width"), h = integer("height");
  const std::string scale_text = token("scale");
  char* end = nullptr;
  const double scale = std::strtod(scale_text.c_str(), &end);
  if (end != scale_text.c_str() + scale_text.size() || !std::isfinite(scale) || scale == 0)
    throw InputError(source + ": PFM header: scale: expected a nonzero number, got '" +
                     EscapeNonPrintable(scale_text) + "'");
  if (w != width || h != height)
    throw InputError(source + ": PFM size: expected " + std::to_string(width) + " x " +
                     std::to_string(height) + " (the depth image's), got " + std::to_string(w) +
                     " x " + std::to_string(h));
  ++at;  // the one whitespace byte after the scale
  const size_t count = static_cast<size_t>(w) * h;
  if (bytes.size() < at || bytes.size() - at != 4 * count)
    throw InputError(source + ": PFM raster: expected " + std::to_string(4 * count) +
                     " bytes of float32, got " +
                     std::to_string(bytes.size() - std::min(at, bytes.size())));
  const bool little = scale < 0;
  std::vector<float> values(count);
  for (int row = 0; row < h; ++row) {  // the file's first row is the image's bottom row
    for (int u = 0; u < w; ++u) {
      const unsigned char* b = reinterpret_cast<const unsigned char*>(bytes.data()) + at +
                               4 * (static_cast<size_t>(row) * w + u);
      const std::uint32_t word = little ? (std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 |
                                           std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24)
                                        : (std::uint32_t(b[3]) | std::uint32_t(b[2]) << 8 |
                                           std::uint32_t(b[1]) << 16 | std::uint32_t(b[0]) << 24);
      float value;
      std::memcpy(&value, &word, sizeof value);
      if (std::isinf(value))
        throw InputError(source + ": PFM raster: row " + std::to_string(h - 1 - row) + ", column " +
                         std::to_string(u) + ": expected a finite value or NaN");
      values[static_cast<size_t>(h - 1 - row) * w + u] = value;
    }
  }
  return values;
}

std::vector<float> ReadPfm(const std::string& path, int width, int height) {
  return ParsePfm(ReadWholeFile(path, "the disparity distortion map"), path, width, height);
}

std::string FormatPfm(const std::vector<float>& values, int width, int height) {
  std::string out = "Pf\n" + std::to_string(width) + " " + std::to_string(height) + "\n-1\n";
  const size_t header = out.size();
  out.resize(header + 4 * values.size());
  for (int row = 0; row < height; ++row) {
    for (int u = 0; u < width; ++u) {
      std::uint32_t word;
      const float value = values[static_cast<size_t>(height - 1 - row) * width + u];
      std::memcpy(&word, &value, sizeof word);
      char* b = out.data() + header + 4 * (static_cast<size_t>(row) * width + u);
      b[0] = static_cast<char>(word & 0xFF);
      b[1] = static_cast<char>((word >> 8) & 0xFF);
      b[2] = static_cast<char>((word >> 16) & 0xFF);
      b[3] = static_cast<char>((word >> 24) & 0xFF);
    }
  }
  return out;
}

}  // namespace lkcalib
