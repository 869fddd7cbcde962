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
#include "lkcalib/io/yaml_section.h"

namespace lkcalib {
namespace {

constexpr double kAny = std::numeric_limits<double>::infinity();

// The nominal constants the planes' depth was converted with (rt-depth's b f).
const YamlFieldTable<DepthIntrinsics> kDepthCameraFields = {
    {"fx", &DepthIntrinsics::fx, "focal length (px), > 0", -kAny, kAny, kRequired},
    {"fy", &DepthIntrinsics::fy, "focal length (px), > 0", -kAny, kAny, kRequired},
    {"cx", &DepthIntrinsics::cx, "principal point (px)", -kAny, kAny, kRequired},
    {"cy", &DepthIntrinsics::cy, "principal point (px)", -kAny, kAny, kRequired},
    {"baseline", &DepthIntrinsics::baseline, "projector-camera baseline (m), > 0", -kAny, kAny,
     kRequired},
};

// Top-level words: the format, and the frame of the planes.
struct Header {
  std::string format, units = "m", frame_plane = "depth";
};
const YamlFieldTable<Header> kHeaderFields = {
    {"format", &Header::format, kCorrespondenceFormat, 0, 0, kRequired},
    {"units", &Header::units, "of every length: m"},
    {"frame_plane", &Header::frame_plane,
     "frame of the planes: depth, or camera (a colour camera; with camera_from_depth, moved "
     "into the depth frame)"},
};

PoseObservation ParsePose(const YAML::Node& node, size_t index, const YamlContext& file,
                          bool planes_only) {
  const YamlContext at_index = file.At("poses[" + std::to_string(index) + "]");
  if (!node.IsMap()) at_index.Fail("pose", "a map with id, plane, laser_points", node);
  PoseObservation pose;
  pose.id = at_index.Integer(at_index.Require(node, "", "id"), "id");
  const YamlContext context = file.At("pose " + std::to_string(pose.id));

  pose.plane_in_camera = ParsePlane(context.Require(node, "", "plane"), context, "plane");

  const YAML::Node points = context.Require(node, "", "laser_points");
  if (!points.IsSequence()) context.Fail("laser_points", "a list of [x, y] points", points);
  if (points.size() < 2 && !(planes_only && points.size() == 0)) {
    context.Fail("laser_points",
                 planes_only ? "no point (a planes-only pose) or at least 2 on the target"
                             : "at least 2 points on the target (an empty list is a planes-only "
                               "file, of a capture without a laser: lkcalib rig takes it)",
                 points);
  }
  pose.points_in_laser.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const std::vector<double> xy =
        context.FiniteVector(points[i], "laser_points[" + std::to_string(i) + "]", 2);
    pose.points_in_laser.emplace_back(xy[0], xy[1]);
  }
  if (node["plane_covariance"]) {
    const std::vector<double> c =
        context.FiniteVector(node["plane_covariance"], "plane_covariance", 16);
    const Eigen::Matrix4d covariance =
        Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(c.data());
    if ((covariance - covariance.transpose()).norm() > 1e-12 * (1.0 + covariance.norm()) ||
        covariance.diagonal().minCoeff() < 0.0)
      context.Fail("plane_covariance", "expected a symmetric matrix with a non-negative diagonal");
    pose.plane_covariance = covariance;
  }
  return pose;
}

}  // namespace

CorrespondenceSet ParseCorrespondences(const std::string& text, const std::string& source,
                                       bool planes_only) {
  const YAML::Node root = LoadYamlMap(text, source, "a map with format and poses");
  const YamlContext file(source, "");
  YAML::Node resolved(YAML::NodeType::Map);  // not kept
  const YamlSection top(root, file, "",
                        KeysOf(kHeaderFields, {"poses", "depth_camera", "camera_from_depth"}),
                        resolved);
  Header header;
  top.Read(kHeaderFields, &header);
  if (header.format != kCorrespondenceFormat) {
    file.Fail("format",
              std::string("expected '") + kCorrespondenceFormat + "', got '" + header.format + "'");
  }
  if (header.units != "m") file.Fail("units", "expected 'm', got '" + header.units + "'");
  CorrespondenceSet set;
  set.frame_plane = header.frame_plane;
  if (set.frame_plane != "depth" && set.frame_plane != "camera") {
    file.Fail("frame_plane", "expected 'depth' or 'camera', got '" + set.frame_plane + "'");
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
    DepthIntrinsics intrinsics;
    YamlSection(camera, file, "depth_camera", KeysOf(kDepthCameraFields), resolved["depth_camera"])
        .Read(kDepthCameraFields, &intrinsics);
    const std::pair<const char*, double> positive[] = {
        {"fx", intrinsics.fx}, {"fy", intrinsics.fy}, {"baseline", intrinsics.baseline}};
    for (const auto& [key, value] : positive) {
      if (!(value > 0)) file.Fail(std::string("depth_camera.") + key, "expected > 0");
    }
    set.depth_camera = intrinsics;
  }
  std::set<int> ids;
  for (size_t j = 0; j < poses.size(); ++j) {
    PoseObservation pose = ParsePose(poses[j], j, file, planes_only);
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
      if (pose.plane_covariance) {  // (n, d) -> (R^T n, d - n . t), to first order
        Eigen::Matrix4d jacobian = Eigen::Matrix4d::Zero();
        jacobian.topLeftCorner<3, 3>() = camera_from_depth.rotation.transpose();
        jacobian.block<1, 3>(3, 0) = -camera_from_depth.translation.transpose();
        jacobian(3, 3) = 1.0;
        pose.plane_covariance = jacobian * *pose.plane_covariance * jacobian.transpose();
      }
    }
    set.poses.push_back(std::move(pose));
  }
  return set;
}

CorrespondenceSet ReadCorrespondences(const std::string& path, bool planes_only) {
  return ParseCorrespondences(ReadWholeFile(path, "correspondence file"), path, planes_only);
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
    if (pose.plane_covariance) {
      const Eigen::Matrix<double, 4, 4, Eigen::RowMajor> c = *pose.plane_covariance;
      out << "    plane_covariance: [";
      for (int i = 0; i < 16; ++i) out << (i ? ", " : "") << c.data()[i];
      out << "]   # nx ny nz d, row-major\n";
    }
  }
  return out.str();
}

void WriteCorrespondences(const std::string& path, const CorrespondenceSet& set) {
  WriteFileAtomically(path, FormatCorrespondences(set));
}

}  // namespace lkcalib
