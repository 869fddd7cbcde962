#include "lkcalib/pipeline/calibrate_rig.h"

#include "lkcalib/common/error.h"
#include "lkcalib/eval/rig_report.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/calibration.h"
#include "lkcalib/io/correspondences.h"
#include "lkcalib/io/geometry_yaml.h"
#include "lkcalib/io/yaml_fields.h"

namespace lkcalib {
namespace {

GivenLink ReadGivenLink(const std::string& path, RigLinkIndex link, const std::string& method) {
  GivenLink given;
  given.link = link;
  given.source = path;
  const std::string name = kRigLinkNames[link];
  const YAML::Node root = LoadYamlFile(path);
  const bool calibration = root.IsMap() && root["format"] && root["format"].IsScalar() &&
                           root["format"].Scalar() == "lkcalib-calibration/1";
  if (!calibration) {
    given.transform = ReadNamedTransform(path, name);
    return given;
  }
  if (link == kCameraFromDepth) {
    throw InputError(path + ": a calibration file holds a laser's transform; camera_from_depth " +
                     "is read from a file with camera_from_depth: {R, t}");
  }
  const CalibrationFile file = ReadCalibration(path);
  const std::string parent = link == kDepthFromLaser ? "depth" : "camera";
  if (file.parent_frame != parent) {
    throw InputError(path + ": parent_frame: expected " + parent + " for " + name + ", got " +
                     file.parent_frame);
  }
  given.transform = file.Method(method, "method").depth_from_laser;
  return given;
}

// The correspondences at `path`, which must have `frame_plane: <frame>`.
CorrespondenceSet ReadRigCorrespondences(const std::string& path, const std::string& frame,
                                         const std::string& what) {
  CorrespondenceSet set = ReadCorrespondences(path);
  if (set.frame_plane != frame) {
    throw InputError(path + ": frame_plane: expected " + frame + " (" + what + "), got " +
                     set.frame_plane);
  }
  return set;
}

}  // namespace

RigSolution CalibrateRig(const RigRequest& request, std::ostream& out) {
  const CorrespondenceSet depth =
      ReadRigCorrespondences(request.depth, "depth", "the depth camera's planes, from extract");
  const CorrespondenceSet color = ReadRigCorrespondences(
      request.color, "camera", "a colour camera's planes, from extract --camera color");
  if (color.camera_from_depth) {
    throw InputError(request.color +
                     ": camera_from_depth: expected none (the rig estimates "
                     "it; to test a known one give it as a link)");
  }
  if (!(request.significance > 0.0 && request.significance < 1.0)) {
    throw InputError("significance: expected a probability between 0 and 1, got " +
                     std::to_string(request.significance));
  }
  std::vector<GivenLink> given;
  const std::string* files[3] = {&request.depth_from_laser, &request.camera_from_depth,
                                 &request.camera_from_laser};
  for (int k = 0; k < 3; ++k) {
    if (!files[k]->empty())
      given.push_back(ReadGivenLink(*files[k], static_cast<RigLinkIndex>(k), request.method));
  }
  RigOptions options;
  options.significance = request.significance;
  options.depth_source = request.depth;
  options.color_source = request.color;
  RigSolution solution = SolveRig(depth.poses, color.poses, given, options);
  out << FormatRigReport(solution);
  if (!request.out.empty()) {
    WriteFileAtomically(request.out, FormatRigYaml(solution, request.depth, request.color));
    out << "wrote " << request.out << "\n";
  }
  return solution;
}

}  // namespace lkcalib
