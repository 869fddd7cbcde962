#include "lkcalib/io/correspondences.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/geometry_yaml.h"
#include "lkcalib/io/read_file.h"
#include "lkcalib/io/yaml_fields.h"

namespace lkcalib {
namespace {

PoseObservation ParsePose(const YAML::Node& node, size_t index, const YamlContext& file) {
  const YamlContext at_index = file.At("poses[" + std::to_string(index) + "]");
  if (!node.IsMap()) at_index.Fail("pose", "a map with id, plane, laser_points", node);
  PoseObservation pose;
  pose.id = at_index.Integer(at_index.Require(node, "", "id"), "id");
  const YamlContext context = file.At("pose " + std::to_string(pose.id));

  pose.plane_in_camera = ParsePlane(context.Require(node, "", "plane"), context, "plane");

  const YAML::Node points = context.Require(node, "", "laser_points");
  if (!points.IsSequence()) context.Fail("laser_points", "a list of [x, y] points", points);
  if (points.size() < 2) {
    context.Fail("laser_points", "at least 2 points on the target", points);
  }
  pose.points_in_laser.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const std::vector<double> xy =
        context.FiniteVector(points[i], "laser_points[" + std::to_string(i) + "]", 2);
    pose.points_in_laser.emplace_back(xy[0], xy[1]);
  }
  return pose;
}

}  // namespace

CorrespondenceSet ParseCorrespondences(const std::string& text, const std::string& source) {
  const YAML::Node root = LoadYamlMap(text, source, "a map with format and poses");
  const YamlContext file(source, "");

  const std::string format = file.String(file.Require(root, "", "format"), "format");
  if (format != kCorrespondenceFormat) {
    file.Fail("format",
              std::string("expected '") + kCorrespondenceFormat + "', got '" + format + "'");
  }
  if (root["units"]) {
    const std::string units = file.String(root["units"], "units");
    if (units != "m") file.Fail("units", "expected 'm', got '" + units + "'");
  }
  CorrespondenceSet set;
  if (root["frame_plane"]) {
    set.frame_plane = file.String(root["frame_plane"], "frame_plane");
    if (set.frame_plane != "depth" && set.frame_plane != "camera") {
      file.Fail("frame_plane", "expected 'depth' or 'camera', got '" + set.frame_plane + "'");
    }
  }
  if (set.frame_plane == "camera") {
    // Without camera_from_depth, a camera-laser calibration: the planes stay where they are.
    if (root["camera_from_depth"])
      set.camera_from_depth = ParseTransform(root["camera_from_depth"], file, "camera_from_depth");
  } else if (root["camera_from_depth"]) {
    file.Fail("camera_from_depth", "only meaningful with frame_plane: camera");
  }
  const YAML::Node poses = file.Require(root, "", "poses");
  if (!poses.IsSequence()) file.Fail("poses", "a list of poses", poses);
  if (root["depth_camera"] && set.CameraFrame() != "depth") {
    file.Fail("depth_camera",
              "only with planes in the depth frame (frame_plane: depth, or camera with "
              "camera_from_depth): it describes the depth conversion of those planes");
  }
  if (root["depth_camera"]) {
    const YAML::Node camera = root["depth_camera"];
    if (!camera.IsMap()) file.Fail("depth_camera", "a map {fx, fy, cx, cy, baseline}", camera);
    for (const auto& entry : camera) {
      const std::string key = entry.first.as<std::string>();
      if (key != "fx" && key != "fy" && key != "cx" && key != "cy" && key != "baseline")
        file.Fail("depth_camera." + key, "unknown key (expected fx, fy, cx, cy, baseline)");
    }
    DepthIntrinsics intrinsics;
    auto positive = [&](const char* key) {
      const double value = file.FiniteDouble(file.Require(camera, "depth_camera", key),
                                             std::string("depth_camera.") + key);
      if (!(value > 0)) file.Fail(std::string("depth_camera.") + key, "expected > 0");
      return value;
    };
    intrinsics.fx = positive("fx");
    intrinsics.fy = positive("fy");
    intrinsics.baseline = positive("baseline");
    intrinsics.cx =
        file.FiniteDouble(file.Require(camera, "depth_camera", "cx"), "depth_camera.cx");
    intrinsics.cy =
        file.FiniteDouble(file.Require(camera, "depth_camera", "cy"), "depth_camera.cy");
    set.depth_camera = intrinsics;
  }
  std::set<int> ids;
  for (size_t j = 0; j < poses.size(); ++j) {
    PoseObservation pose = ParsePose(poses[j], j, file);
    if (!ids.insert(pose.id).second) {
      file.At("pose " + std::to_string(pose.id))
          .Fail("id", "expected unique pose ids, got a duplicate");
    }
    if (set.camera_from_depth) {
      // n_c . (R p_depth + t) = d_c  <=>  (R^T n_c) . p_depth = d_c - n_c . t
      const RigidTransform& camera_from_depth = *set.camera_from_depth;
      const Plane& in_camera = pose.plane_in_camera;
      pose.plane_in_camera =
          Plane{camera_from_depth.rotation.transpose() * in_camera.normal,
                in_camera.distance - in_camera.normal.dot(camera_from_depth.translation)}
              .Canonical();
    }
    set.poses.push_back(std::move(pose));
  }
  return set;
}

CorrespondenceSet ReadCorrespondences(const std::string& path) {
  return ParseCorrespondences(ReadWholeFile(path, "correspondence file"), path);
}

std::string FormatCorrespondences(const CorrespondenceSet& set) {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  out << "format: " << kCorrespondenceFormat << "\n";
  out << "units: m\n";
  out << "frame_plane: " << set.CameraFrame() << "\n";
  if (set.depth_camera) {
    const DepthIntrinsics& k = *set.depth_camera;
    out << "depth_camera: {fx: " << k.fx << ", fy: " << k.fy << ", cx: " << k.cx << ", cy: " << k.cy
        << ", baseline: " << k.baseline << "}   # nominal intrinsics of the depth conversion\n";
  }
  out << "poses:\n";
  for (const PoseObservation& pose : set.poses) {
    out << "  - id: " << pose.id << "\n";
    out << "    plane: " << FormatPlane(pose.plane_in_camera) << "\n";
    out << "    laser_points: [";
    for (size_t i = 0; i < pose.points_in_laser.size(); ++i) {
      out << (i ? ", " : "") << "[" << pose.points_in_laser[i].x() << ", "
          << pose.points_in_laser[i].y() << "]";
    }
    out << "]\n";
  }
  return out.str();
}

void WriteCorrespondences(const std::string& path, const CorrespondenceSet& set) {
  WriteFileAtomically(path, FormatCorrespondences(set));
}

}  // namespace lkcalib
