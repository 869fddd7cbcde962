#include "lkcalib/io/dataset.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <stdexcept>

#include "lkcalib/common/error.h"
#include "lkcalib/io/geometry_yaml.h"
#include "lkcalib/io/yaml_fields.h"
#include "lkcalib/io/yaml_section.h"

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

constexpr double kAny = std::numeric_limits<double>::infinity();

// The pinhole keys every camera stream has.
template <typename Camera>
YamlFieldTable<Camera> PinholeFields() {
  return {
      {"width", &Camera::width, "image width (px)", 1, 100000, kRequired},
      {"height", &Camera::height, "image height (px)", 1, 100000, kRequired},
      {"fx", &Camera::fx, "focal length (px), > 0", -kAny, kAny, kRequired},
      {"fy", &Camera::fy, "focal length (px), > 0", -kAny, kAny, kRequired},
      {"cx", &Camera::cx, "principal point (px)", -kAny, kAny, kRequired},
      {"cy", &Camera::cy, "principal point (px)", -kAny, kAny, kRequired},
  };
}

// A depth camera's block beyond its pinhole: version 1's `depth_camera`, version 2's depth
// stream.
YamlFieldTable<DepthIntrinsics> DepthFields() {
  YamlFieldTable<DepthIntrinsics> fields = PinholeFields<DepthIntrinsics>();
  fields.push_back({"baseline", &DepthIntrinsics::baseline, "projector-camera baseline (m)"});
  fields.push_back({"raw_offset", &DepthIntrinsics::raw_offset,
                    "raw value at infinite range (raw frames only)"});
  fields.push_back({"depth_scale", &DepthIntrinsics::depth_scale, "metres a stored depth unit, > 0",
                    -kAny, kAny, kRequired});
  return fields;
}

const YamlFieldTable<LaserGeometry> kLaserFields = {
    {"angle_min", &LaserGeometry::angle_min, "first beam's angle (rad)", -kAny, kAny, kRequired},
    {"angle_increment", &LaserGeometry::angle_increment, "beam spacing (rad), != 0", -kAny, kAny,
     kRequired},
    {"beams", &LaserGeometry::beams, "beams a scan", 1, 100000, kRequired},
    {"range_min", &LaserGeometry::range_min, "m", -kAny, kAny, kRequired},
    {"range_max", &LaserGeometry::range_max, "m, > range_min", -kAny, kAny, kRequired},
};

void ParseDepth(const YAML::Node& node, const YamlContext& file, const std::string& field,
                const std::set<std::string>& more, DepthIntrinsics* d,
                std::string* depth_unit = nullptr) {
  YAML::Node resolved(YAML::NodeType::Map);  // not kept
  const YamlFieldTable<DepthIntrinsics> fields = DepthFields();
  std::set<std::string> keys = KeysOf(fields, more);
  if (depth_unit) keys.insert({"distortion", "coefficients", "depth_unit"});
  YamlSection(node, file, field, keys, resolved).Read(fields, d);
  if (d->width <= 0 || d->height <= 0 || !(d->fx > 0) || !(d->fy > 0) || !(d->depth_scale > 0)) {
    file.Fail(field, "expected positive width, height, fx, fy and depth_scale");
  }
  if (!depth_unit) return;
  ParseLensDistortionKeys(node, file, field, d);
  std::string error;
  if (!d->Check(&error)) file.Fail(field, error);
  if (node["depth_unit"]) {
    *depth_unit = file.String(node["depth_unit"], field + ".depth_unit");
    if (depth_unit->empty()) file.Fail(field + ".depth_unit", "expected a file name");
  }
}

void ParseLaser(const YAML::Node& node, const YamlContext& file, const std::string& field,
                const std::set<std::string>& more, LaserGeometry* l) {
  YAML::Node resolved(YAML::NodeType::Map);  // not kept
  YamlSection(node, file, field, KeysOf(kLaserFields, more), resolved).Read(kLaserFields, l);
  if (l->beams <= 0 || !(l->angle_increment != 0) || !(l->range_max > l->range_min)) {
    file.Fail(field, "expected beams > 0, angle_increment != 0, range_max > range_min");
  }
}

void ParseColor(const YAML::Node& node, const YamlContext& file, const std::string& field,
                PinholeCamera* camera, bool* known) {
  YAML::Node resolved(YAML::NodeType::Map);  // not kept
  YamlFieldTable<PinholeCamera> fields = PinholeFields<PinholeCamera>();
  const std::set<std::string> keys = KeysOf(fields, {"kind", "distortion", "coefficients"});
  // The intrinsics are all there or none (the image size alone: not calibrated yet).
  int given = 0;
  for (const char* key : {"fx", "fy", "cx", "cy"}) given += node.IsMap() && node[key] ? 1 : 0;
  *known = given > 0;
  if (given == 0) {
    fields.resize(2);  // width, height
    camera->fx = camera->fy = 1.0;
    camera->cx = camera->cy = 0.0;
  }
  YamlSection(node, file, field, keys, resolved).Read(fields, camera);
  if (!*known && node["distortion"])
    file.Fail(field + ".distortion", "expected fx, fy, cx and cy with a distortion model");
  ParseLensDistortionKeys(node, file, field, camera);
  std::string error;
  if (!camera->Check(&error)) file.Fail(field, error);
}

DatasetStream ParseStream(const std::string& name, const YAML::Node& node,
                          const YamlContext& file) {
  const std::string field = "streams." + name;
  if (!node.IsMap()) file.Fail(field, "a map with the stream's kind and geometry", node);
  for (const char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
      file.Fail(field, "expected a name of letters, digits and '_'");
  }
  DatasetStream stream;
  stream.name = name;
  const std::string kind = file.String(file.Require(node, field, "kind"), field + ".kind");
  if (kind == "depth") {
    stream.kind = StreamKind::kDepth;
    ParseDepth(node, file, field, {"kind"}, &stream.depth, &stream.depth_unit);
  } else if (kind == "laser") {
    stream.kind = StreamKind::kLaser;
    ParseLaser(node, file, field, {"kind"}, &stream.laser);
  } else if (kind == "color") {
    stream.kind = StreamKind::kColor;
    ParseColor(node, file, field, &stream.camera, &stream.intrinsics_known);
  } else {
    file.Fail(field + ".kind", "expected depth, laser or color, got '" + kind + "'");
  }
  return stream;
}

// Version 2's streams, or version 1's depth_camera and laser blocks as the streams
// "depth" and "laser".
void ParseStreams(const YAML::Node& root, const YamlContext& file, bool version1,
                  Dataset* dataset) {
  if (version1) {
    if (root["depth_camera"])
      ParseDepth(root["depth_camera"], file, "depth_camera", {},
                 &dataset->AddStream("depth", StreamKind::kDepth).depth);
    if (root["laser"])
      ParseLaser(root["laser"], file, "laser", {},
                 &dataset->AddStream("laser", StreamKind::kLaser).laser);
    return;
  }
  const YAML::Node streams = file.Require(root, "", "streams");
  if (!streams.IsMap() || streams.size() == 0)
    file.Fail("streams", "a map of the sensors' streams by name", streams);
  for (const auto& entry : streams) {
    const std::string name = file.Key(entry.first, "streams");
    DatasetStream stream = ParseStream(name, entry.second, file);
    if (const DatasetStream* other = dataset->Find(stream.kind)) {
      file.Fail("streams." + name, std::string("expected at most one stream of kind ") +
                                       ToString(stream.kind) + ", '" + other->name +
                                       "' is one already");
    }
    dataset->streams.push_back(stream);
  }
}

// A pose's files: version 2's `files` and `raw` maps, version 1's depth, laser and
// depth_raw keys.
void ParsePoseFiles(const YAML::Node& node, const YamlContext& context, bool version1,
                    const Dataset& dataset, DatasetPose* pose) {
  const YamlContext& file = context;
  if (version1) {
    if (node["depth"]) pose->files["depth"] = context.String(node["depth"], "depth");
    if (node["laser"]) pose->files["laser"] = context.String(node["laser"], "laser");
    if (node["depth_raw"]) pose->raw["depth"] = context.String(node["depth_raw"], "depth_raw");
    if (pose->files.empty()) context.Fail("depth", "expected a depth frame, a laser scan or both");
    if (pose->Has("depth") && !dataset.Find(StreamKind::kDepth))
      file.Fail("depth_camera", "expected the depth camera's block: the pose has depth");
    if (pose->Has("laser") && !dataset.Find(StreamKind::kLaser))
      file.Fail("laser", "expected the laser's block: the pose has a laser scan");
    return;
  }
  auto read_map = [&](const char* key, std::map<std::string, std::string>* out, bool raw) {
    const YAML::Node map = node[key];
    if (!map) return;
    if (!map.IsMap()) context.Fail(key, "a map from stream name to file", map);
    for (const auto& entry : map) {
      const std::string stream = context.Key(entry.first, key);
      const std::string field = std::string(key) + "." + stream;
      const DatasetStream* known = nullptr;
      for (const DatasetStream& s : dataset.streams) known = s.name == stream ? &s : known;
      if (known == nullptr) context.Fail(field, "expected the name of one of the streams");
      if (raw && known->kind == StreamKind::kColor)
        context.Fail(field,
                     "expected a depth stream (its raw disparity) or a laser stream (every scan "
                     "of the pose)");
      (*out)[stream] = context.String(entry.second, field);
    }
  };
  read_map("files", &pose->files, false);
  read_map("raw", &pose->raw, true);
  if (pose->files.empty()) context.Fail("files", "expected the file of at least one stream");
}

}  // namespace

const char* ToString(StreamKind kind) {
  static constexpr const char* kNames[] = {"depth", "laser", "color"};  // in StreamKind's order
  return kNames[static_cast<int>(kind)];
}

std::string DatasetPose::File(const std::string& stream) const {
  const auto found = files.find(stream);
  return found == files.end() ? std::string() : found->second;
}

std::optional<RigidTransform> Dataset::CameraFromLaser() const {
  if (!depth_from_laser || !camera_from_depth) return std::nullopt;
  return *camera_from_depth * *depth_from_laser;
}

std::string Dataset::Path(const std::string& relative) const {
  return (std::filesystem::path(folder) / relative).string();
}

const DatasetStream* Dataset::Find(StreamKind kind) const {
  for (const DatasetStream& stream : streams) {
    if (stream.kind == kind) return &stream;
  }
  return nullptr;
}

const DatasetStream& Dataset::Depth() const {
  const DatasetStream* stream = Find(StreamKind::kDepth);
  if (stream == nullptr)
    throw InputError(Path("dataset.yaml") + ": streams: expected a depth stream, there is none");
  return *stream;
}

const DatasetStream& Dataset::Laser() const {
  const DatasetStream* stream = Find(StreamKind::kLaser);
  if (stream == nullptr)
    throw InputError(Path("dataset.yaml") + ": streams: expected a laser stream, there is none");
  return *stream;
}

DatasetStream& Dataset::AddStream(const std::string& name, StreamKind kind) {
  for (const DatasetStream& stream : streams) {
    if (stream.name == name || stream.kind == kind)
      throw std::logic_error("dataset stream '" + name + "' added twice");
  }
  DatasetStream stream;
  stream.name = name;
  stream.kind = kind;
  streams.push_back(stream);
  return streams.back();
}

std::string Dataset::DepthFile(const DatasetPose& pose) const {
  const DatasetStream* stream = Find(StreamKind::kDepth);
  return stream == nullptr ? std::string() : pose.File(stream->name);
}

std::string Dataset::LaserFile(const DatasetPose& pose) const {
  const DatasetStream* stream = Find(StreamKind::kLaser);
  return stream == nullptr ? std::string() : pose.File(stream->name);
}

Dataset ReadDataset(const std::string& folder) {
  const std::string manifest = (std::filesystem::path(folder) / "dataset.yaml").string();
  const YAML::Node root = LoadYamlFile(manifest);
  const YamlContext file(manifest, "");
  if (!root.IsMap()) file.Fail("document", "a map", root);
  const std::string format = file.String(file.Require(root, "", "format"), "format");
  const bool version1 = format == kDatasetFormatV1;
  if (format != kDatasetFormat && !version1) {
    file.Fail("format", std::string("expected '") + kDatasetFormat + "' (or '" + kDatasetFormatV1 +
                            "'), got '" + format + "'");
  }
  Dataset dataset;
  dataset.folder = folder;
  if (root["source"]) dataset.source = file.String(root["source"], "source");
  ParseStreams(root, file, version1, &dataset);
  const DatasetStream* depth = dataset.Find(StreamKind::kDepth);
  const DatasetStream* laser = dataset.Find(StreamKind::kLaser);

  if (root["ground_truth"]) {
    const YAML::Node truth = root["ground_truth"];
    dataset.depth_from_laser =
        ParseTransform(file.Require(truth, "ground_truth", "depth_from_laser"), file,
                       "ground_truth.depth_from_laser");
    if (truth["camera_from_depth"])
      dataset.camera_from_depth =
          ParseTransform(truth["camera_from_depth"], file, "ground_truth.camera_from_depth");
  }

  if (root["target_size"]) {
    const std::vector<double> size = file.FiniteVector(root["target_size"], "target_size", 2);
    if (!(size[0] > 0.01 && size[1] > 0.01 && size[0] < 10 && size[1] < 10))
      file.Fail("target_size", "expected [width, height] in metres, each in (0.01, 10)",
                root["target_size"]);
    dataset.target_size = std::array<double, 2>{size[0], size[1]};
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
    ParsePoseFiles(node, context, version1, dataset, &pose);
    if (node["accelerometer"]) {
      const std::vector<double> a = context.FiniteVector(node["accelerometer"], "accelerometer", 3);
      pose.accelerometer = std::array<double, 3>{a[0], a[1], a[2]};
    }
    if (node["roi"]) {
      if (depth == nullptr) context.Fail("roi", "expected a depth stream for the ROI to select in");
      pose.roi = ParseRoi(node["roi"], context, depth->depth);
    }
    const int beams = laser != nullptr ? laser->laser.beams : 0;
    if (node["laser_beams"]) {
      if (laser == nullptr) context.Fail("laser_beams", "expected a laser stream");
      pose.laser_beams = ParseBeamInterval(node["laser_beams"], context, "laser_beams", beams);
    }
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
        if (laser == nullptr) context.Fail("ground_truth.laser_beams", "expected a laser stream");
        gt.laser_beams =
            ParseBeamInterval(truth["laser_beams"], context, "ground_truth.laser_beams", beams);
      }
      pose.ground_truth = gt;
    }
    dataset.poses.push_back(pose);
  }
  return dataset;
}

}  // namespace lkcalib
