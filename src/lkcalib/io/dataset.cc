#include "lkcalib/io/dataset.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/common/format.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/geometry_yaml.h"
#include "lkcalib/io/png.h"
#include "lkcalib/io/yaml_fields.h"

namespace lkcalib {
namespace {

std::array<int, 2> ParseBeamInterval(const YAML::Node& node, const YamlContext& context,
                                     const std::string& field, int beams) {
  if (!node.IsSequence() || node.size() != 2)
    context.Fail(field, "[first, last] beam indices", node);
  const int first = context.Integer(node[0], field + "[0]");
  const int last = context.Integer(node[1], field + "[1]");
  if (first < 0 || last < first || last >= beams) {
    context.Fail(field, "expected 0 <= first <= last < " + std::to_string(beams));
  }
  return {first, last};
}

RegionOfInterest ParseRoi(const YAML::Node& node, const YamlContext& context,
                          const DepthIntrinsics& depth) {
  RegionOfInterest roi;
  if (!node.IsMap()) context.Fail("roi", "a map with box or polygon", node);
  if (node["box"]) {
    const std::vector<double> b = context.FiniteVector(node["box"], "roi.box", 4);
    std::array<int, 4> box{};
    for (int k = 0; k < 4; ++k) box[k] = static_cast<int>(std::lround(b[k]));
    if (box[0] < 0 || box[1] < 0 || box[2] < box[0] || box[3] < box[1] || box[2] >= depth.width ||
        box[3] >= depth.height) {
      context.Fail("roi.box", "expected [u_min, v_min, u_max, v_max] inside the image");
    }
    roi.box = box;
  } else if (node["polygon"]) {
    const YAML::Node polygon = node["polygon"];
    if (!polygon.IsSequence() || polygon.size() < 3)
      context.Fail("roi.polygon", "at least 3 [u, v] vertices", polygon);
    for (size_t i = 0; i < polygon.size(); ++i) {
      const std::vector<double> uv =
          context.FiniteVector(polygon[i], "roi.polygon[" + std::to_string(i) + "]", 2);
      roi.polygon.push_back({uv[0], uv[1]});
    }
  } else {
    context.Fail("roi", "expected a box or a polygon key");
  }
  return roi;
}

}  // namespace

std::string Dataset::Path(const std::string& relative) const {
  return (std::filesystem::path(folder) / relative).string();
}

Dataset ReadDataset(const std::string& folder) {
  const std::string manifest = (std::filesystem::path(folder) / "dataset.yaml").string();
  const YAML::Node root = LoadYamlFile(manifest);
  const YamlContext file(manifest, "");
  if (!root.IsMap()) file.Fail("document", "a map", root);
  const std::string format = file.String(file.Require(root, "", "format"), "format");
  if (format != kDatasetFormat)
    file.Fail("format", std::string("expected '") + kDatasetFormat + "', got '" + format + "'");
  Dataset dataset;
  dataset.folder = folder;
  if (root["source"]) dataset.source = file.String(root["source"], "source");

  // depth_camera and laser may be left out when no pose has that device's data (an
  // import of one device); the poses are checked against that below.
  dataset.has_depth_camera = static_cast<bool>(root["depth_camera"]);
  if (dataset.has_depth_camera) {
    const YAML::Node depth = root["depth_camera"];
    DepthIntrinsics& d = dataset.depth_camera;
    d.width = file.Integer(file.Require(depth, "depth_camera", "width"), "depth_camera.width");
    d.height = file.Integer(file.Require(depth, "depth_camera", "height"), "depth_camera.height");
    d.fx = file.FiniteDouble(file.Require(depth, "depth_camera", "fx"), "depth_camera.fx");
    d.fy = file.FiniteDouble(file.Require(depth, "depth_camera", "fy"), "depth_camera.fy");
    d.cx = file.FiniteDouble(file.Require(depth, "depth_camera", "cx"), "depth_camera.cx");
    d.cy = file.FiniteDouble(file.Require(depth, "depth_camera", "cy"), "depth_camera.cy");
    if (depth["baseline"])
      d.baseline = file.FiniteDouble(depth["baseline"], "depth_camera.baseline");
    if (depth["raw_offset"])
      d.raw_offset = file.FiniteDouble(depth["raw_offset"], "depth_camera.raw_offset");
    d.depth_scale = file.FiniteDouble(file.Require(depth, "depth_camera", "depth_scale"),
                                      "depth_camera.depth_scale");
    if (d.width <= 0 || d.height <= 0 || !(d.fx > 0) || !(d.fy > 0) || !(d.depth_scale > 0)) {
      file.Fail("depth_camera", "expected positive width, height, fx, fy and depth_scale");
    }
  }
  DepthIntrinsics& d = dataset.depth_camera;

  dataset.has_laser = static_cast<bool>(root["laser"]);
  if (dataset.has_laser) {
    const YAML::Node laser = root["laser"];
    LaserGeometry& l = dataset.laser;
    l.angle_min = file.FiniteDouble(file.Require(laser, "laser", "angle_min"), "laser.angle_min");
    l.angle_increment =
        file.FiniteDouble(file.Require(laser, "laser", "angle_increment"), "laser.angle_increment");
    l.beams = file.Integer(file.Require(laser, "laser", "beams"), "laser.beams");
    l.range_min = file.FiniteDouble(file.Require(laser, "laser", "range_min"), "laser.range_min");
    l.range_max = file.FiniteDouble(file.Require(laser, "laser", "range_max"), "laser.range_max");
    if (l.beams <= 0 || !(l.angle_increment != 0) || !(l.range_max > l.range_min)) {
      file.Fail("laser", "expected beams > 0, angle_increment != 0, range_max > range_min");
    }
  }
  LaserGeometry& l = dataset.laser;

  if (root["ground_truth"]) {
    const YAML::Node truth = root["ground_truth"];
    dataset.depth_from_laser =
        ParseTransform(file.Require(truth, "ground_truth", "depth_from_laser"), file,
                       "ground_truth.depth_from_laser");
  }

  const YAML::Node poses = file.Require(root, "", "poses");
  if (!poses.IsSequence()) file.Fail("poses", "a list of poses", poses);
  std::set<int> ids;
  for (size_t j = 0; j < poses.size(); ++j) {
    const YAML::Node node = poses[j];
    const YamlContext at_index = file.At("poses[" + std::to_string(j) + "]");
    DatasetPose pose;
    pose.id = at_index.Integer(at_index.Require(node, "", "id"), "id");
    const YamlContext context = file.At("pose " + std::to_string(pose.id));
    if (!ids.insert(pose.id).second)
      context.Fail("id", "expected unique pose ids, got a duplicate");
    if (node["depth"]) pose.depth = context.String(node["depth"], "depth");
    if (node["laser"]) pose.laser = context.String(node["laser"], "laser");
    if (pose.depth.empty() && pose.laser.empty())
      context.Fail("depth", "expected a depth frame, a laser scan or both");
    if (!pose.depth.empty() && !dataset.has_depth_camera)
      file.Fail("depth_camera", "expected the depth camera's block: pose " +
                                    std::to_string(pose.id) + " has depth");
    if (!pose.laser.empty() && !dataset.has_laser)
      file.Fail("laser", "expected the laser's block: pose " + std::to_string(pose.id) +
                             " has a laser scan");
    if (node["accelerometer"]) {
      const std::vector<double> a = context.FiniteVector(node["accelerometer"], "accelerometer", 3);
      pose.accelerometer = std::array<double, 3>{a[0], a[1], a[2]};
    }
    if (node["depth_raw"]) pose.depth_raw = context.String(node["depth_raw"], "depth_raw");
    if (node["roi"]) pose.roi = ParseRoi(node["roi"], context, d);
    if (node["laser_beams"])
      pose.laser_beams = ParseBeamInterval(node["laser_beams"], context, "laser_beams", l.beams);
    if (node["ground_truth"]) {
      const YAML::Node truth = node["ground_truth"];
      PoseGroundTruth gt;
      gt.plane_in_depth = ParsePlane(context.Require(truth, "ground_truth", "plane"), context,
                                     "ground_truth.plane");
      if (truth["mask"]) gt.mask = context.String(truth["mask"], "ground_truth.mask");
      if (truth["obstacle_ranges"]) {
        gt.obstacle_ranges =
            context.String(truth["obstacle_ranges"], "ground_truth.obstacle_ranges");
      }
      if (truth["laser_beams"]) {
        gt.laser_beams =
            ParseBeamInterval(truth["laser_beams"], context, "ground_truth.laser_beams", l.beams);
      }
      pose.ground_truth = gt;
    }
    dataset.poses.push_back(pose);
  }
  return dataset;
}

std::string FormatManifest(const Dataset& dataset) {
  std::ostringstream out;
  const DepthIntrinsics& d = dataset.depth_camera;
  const LaserGeometry& l = dataset.laser;
  out << "format: " << kDatasetFormat << "\n";
  if (!dataset.source.empty()) out << "source: \"" << dataset.source << "\"\n";
  if (dataset.has_depth_camera) {
    out << "depth_camera: {width: " << d.width << ", height: " << d.height
        << ", fx: " << RoundTrip(d.fx) << ", fy: " << RoundTrip(d.fy) << ", cx: " << RoundTrip(d.cx)
        << ", cy: " << RoundTrip(d.cy) << ", baseline: " << RoundTrip(d.baseline)
        << ", depth_scale: " << RoundTrip(d.depth_scale);
    if (d.raw_offset > 0) out << ", raw_offset: " << RoundTrip(d.raw_offset);
    out << "}   # PNG value x depth_scale = m\n";
  }
  if (dataset.has_laser)
    out << "laser: {angle_min: " << RoundTrip(l.angle_min)
        << ", angle_increment: " << RoundTrip(l.angle_increment) << ", beams: " << l.beams
        << ", range_min: " << RoundTrip(l.range_min) << ", range_max: " << RoundTrip(l.range_max)
        << "}   # rad, m\n";
  if (dataset.depth_from_laser) {
    out << "ground_truth:\n  depth_from_laser: " << FormatTransform(*dataset.depth_from_laser)
        << "\n";
  }
  out << "poses:\n";
  for (const DatasetPose& pose : dataset.poses) {
    out << "  - id: " << pose.id << "\n";
    if (!pose.depth.empty()) out << "    depth: " << pose.depth << "\n";
    if (!pose.laser.empty()) out << "    laser: " << pose.laser << "\n";
    if (pose.accelerometer) {
      const auto& a = *pose.accelerometer;
      out << "    accelerometer: [" << RoundTrip(a[0]) << ", " << RoundTrip(a[1]) << ", "
          << RoundTrip(a[2]) << "]   # m/s^2, libfreenect's axes\n";
    }
    if (!pose.depth_raw.empty()) out << "    depth_raw: " << pose.depth_raw << "\n";
    if (pose.roi && pose.roi->box) {
      const auto& b = *pose.roi->box;
      out << "    roi: {box: [" << b[0] << ", " << b[1] << ", " << b[2] << ", " << b[3] << "]}\n";
    } else if (pose.roi) {
      out << "    roi: {polygon: [";
      for (size_t i = 0; i < pose.roi->polygon.size(); ++i) {
        out << (i ? ", " : "") << "[" << RoundTrip(pose.roi->polygon[i][0]) << ", "
            << RoundTrip(pose.roi->polygon[i][1]) << "]";
      }
      out << "]}\n";
    }
    if (pose.laser_beams)
      out << "    laser_beams: [" << (*pose.laser_beams)[0] << ", " << (*pose.laser_beams)[1]
          << "]\n";
    if (pose.ground_truth) {
      const PoseGroundTruth& gt = *pose.ground_truth;
      out << "    ground_truth:\n      plane: " << FormatPlane(gt.plane_in_depth) << "\n";
      if (!gt.mask.empty()) out << "      mask: " << gt.mask << "\n";
      out << "      laser_beams: [" << gt.laser_beams[0] << ", " << gt.laser_beams[1] << "]\n";
      if (!gt.obstacle_ranges.empty())
        out << "      obstacle_ranges: " << gt.obstacle_ranges << "\n";
    }
  }
  return out.str();
}

void WriteManifest(const Dataset& dataset) {
  WriteFileAtomically(dataset.Path("dataset.yaml"), FormatManifest(dataset));
}

LaserScanRecord ReadLaserCsv(const std::string& path, const LaserGeometry& geometry) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open laser scan");
  std::string line;
  if (!std::getline(in, line))
    throw InputError(path + ": header: expected a header line, got an empty file");
  LaserScanRecord scan;
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::stringstream stream(line);
    std::string field;
    while (std::getline(stream, field, ',')) fields.push_back(field);
    if (line.back() == ',') fields.emplace_back();
    const std::string where = path + ": line " + std::to_string(line_number) + ": ";
    if (fields.size() < 3) throw InputError(where + "expected index,angle,range[,intensity]");
    auto parse = [&](const std::string& text, const char* name) -> std::optional<double> {
      if (text.empty()) return std::nullopt;
      size_t used = 0;
      double value = 0.0;
      try {
        value = std::stod(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != text.size() || !std::isfinite(value)) {
        std::string message = where;
        message.append(name)
            .append(": expected a finite number or empty, got '")
            .append(text)
            .append("'");
        throw InputError(message);
      }
      return value;
    };
    const std::optional<double> index = parse(fields[0], "index");
    if (!index || *index != static_cast<double>(scan.angles.size())) {
      throw InputError(where + "index: expected " + std::to_string(scan.angles.size()) + ", got '" +
                       fields[0] + "'");
    }
    const std::optional<double> angle = parse(fields[1], "angle");
    if (!angle) throw InputError(where + "angle: expected a number");
    std::optional<double> range = parse(fields[2], "range");
    if (range && (*range < 0.0)) throw InputError(where + "range: expected >= 0 metres or empty");
    scan.angles.push_back(*angle);
    scan.ranges.push_back(range);
    scan.intensities.push_back(fields.size() > 3 ? parse(fields[3], "intensity") : std::nullopt);
  }
  if (static_cast<int>(scan.angles.size()) != geometry.beams) {
    throw InputError(path + ": beams: expected " + std::to_string(geometry.beams) +
                     " rows (laser.beams), got " + std::to_string(scan.angles.size()));
  }
  return scan;
}

namespace {

// index,angle,range[,intensity] rows, exact decimals, empty fields for missing values.
std::string FormatScanCsv(const LaserScanRecord& scan, bool intensities) {
  std::ostringstream out;
  out << (intensities ? "index,angle,range,intensity\n" : "index,angle,range\n");
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (size_t i = 0; i < scan.angles.size(); ++i) {
    out << i << "," << scan.angles[i] << ",";
    if (scan.ranges[i]) out << *scan.ranges[i];
    if (intensities) {
      out << ",";
      if (scan.intensities[i]) out << *scan.intensities[i];
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace

std::string FormatLaserCsv(const LaserScanRecord& scan) { return FormatScanCsv(scan, true); }

std::string FormatRangesCsv(const LaserScanRecord& scan) { return FormatScanCsv(scan, false); }

DepthImage ReadDepthPng(const std::string& path, const DepthIntrinsics& intrinsics) {
  GrayImage image = ReadGrayPng(path);
  if (image.bit_depth != 16)
    throw InputError(path + ": expected a 16-bit single-channel depth PNG, got 8 bits");
  if (image.width != intrinsics.width || image.height != intrinsics.height) {
    throw InputError(path + ": size: expected " + std::to_string(intrinsics.width) + "x" +
                     std::to_string(intrinsics.height) + " (depth_camera), got " +
                     std::to_string(image.width) + "x" + std::to_string(image.height));
  }
  DepthImage depth;
  depth.width = image.width;
  depth.height = image.height;
  depth.values = std::move(image.values);
  return depth;
}

void WritePng16(const std::string& path, int width, int height,
                const std::vector<std::uint16_t>& values) {
  WriteFileAtomically(path, EncodeGrayPng({width, height, 16, values}));
}

void WritePng8(const std::string& path, int width, int height,
               const std::vector<std::uint8_t>& values) {
  WriteFileAtomically(path, EncodeGrayPng({width, height, 8, {values.begin(), values.end()}}));
}

std::vector<std::uint8_t> ReadPng8(const std::string& path, int width, int height) {
  const GrayImage image = ReadGrayPng(path);
  if (image.bit_depth != 8) throw InputError(path + ": expected an 8-bit mask PNG");
  if (image.width != width || image.height != height)
    throw InputError(path + ": size: expected the depth image's size");
  return std::vector<std::uint8_t>(image.values.begin(), image.values.end());
}

}  // namespace lkcalib
