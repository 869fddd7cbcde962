#include "lkcalib/pipeline/calibrate_rig.h"

#include <algorithm>

#include "lkcalib/common/error.h"
#include "lkcalib/eval/rig_report.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/calibration.h"
#include "lkcalib/io/correspondences.h"
#include "lkcalib/io/depth_unit_file.h"
#include "lkcalib/io/geometry_yaml.h"
#include "lkcalib/io/read_file.h"
#include "lkcalib/io/yaml_fields.h"
#include "lkcalib/pipeline/calibrate_planes_rig.h"

namespace lkcalib {
namespace {

GivenLink ReadGivenLink(const std::string& path, RigLinkIndex link, const std::string& method) {
  GivenLink given;
  given.link = link;
  given.source = path;
  const std::string name = kRigLinkNames[link];
  // The Kinect toolbox's OpenCV YAML: dR, dt with its stated err_dR, err_dt.
  if (const std::optional<KinectToolboxCalibration> toolbox =
          link == kCameraFromDepth ? ReadIfKinectToolboxYaml(path) : std::nullopt) {
    if (!toolbox->camera_from_depth) throw InputError(path + ": dR: expected the toolbox's link");
    given.transform = *toolbox->camera_from_depth;
    for (int k = 0; k < 3; ++k) {
      if (toolbox->rotation_sigma)
        given.covariance(k, k) = (*toolbox->rotation_sigma)[k] * (*toolbox->rotation_sigma)[k];
      if (toolbox->translation_sigma)
        given.covariance(3 + k, 3 + k) =
            (*toolbox->translation_sigma)[k] * (*toolbox->translation_sigma)[k];
    }
    return given;
  }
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

// The correspondences in `text` (of `path`), which must have `frame_plane: <frame>`; poses
// without laser points are taken (a planes-only file).
CorrespondenceSet ParseRigCorrespondences(const std::string& text, const std::string& path,
                                          const std::string& frame, const std::string& what) {
  CorrespondenceSet set = ParseCorrespondences(text, path, /*planes_only=*/true);
  if (set.frame_plane != frame) {
    throw InputError(path + ": frame_plane: expected " + frame + " (" + what + "), got " +
                     set.frame_plane);
  }
  return set;
}

bool PlanesOnly(const CorrespondenceSet& set) {
  return std::all_of(set.poses.begin(), set.poses.end(),
                     [](const PoseObservation& pose) { return pose.points_in_laser.empty(); });
}

}  // namespace

void CalibrateRig(const RigRequest& request, std::ostream& out) {
  const std::string depth_text = ReadWholeFile(request.depth, "correspondence file");
  const std::string color_text = ReadWholeFile(request.color, "correspondence file");
  const CorrespondenceSet depth = ParseRigCorrespondences(
      depth_text, request.depth, "depth", "the depth camera's planes, from extract");
  const CorrespondenceSet color = ParseRigCorrespondences(
      color_text, request.color, "camera", "a colour camera's planes, from extract --camera color");
  if (color.camera_from_depth) {
    throw InputError(request.color +
                     ": camera_from_depth: expected none (the rig estimates "
                     "it; to test a known one give it as a link)");
  }
  if (!(request.significance > 0.0 && request.significance < 1.0)) {
    throw InputError("significance: expected a probability between 0 and 1, got " +
                     std::to_string(request.significance));
  }
  const bool planes_only = PlanesOnly(depth);
  if (planes_only != PlanesOnly(color)) {
    const std::string& without = planes_only ? request.depth : request.color;
    throw InputError(without + ": laser_points: expected a laser's points as in " +
                     (planes_only ? request.color : request.depth) +
                     ", or planes only in both files");
  }
  if (planes_only) {
    if (!request.depth_from_laser.empty() || !request.camera_from_laser.empty()) {
      throw InputError((request.depth_from_laser.empty() ? request.camera_from_laser
                                                         : request.depth_from_laser) +
                       ": a laser's link given, but the correspondences have no laser");
    }
    PlanesRigRequest planes;
    planes.depth_file = request.depth;
    planes.color_file = request.color;
    planes.depth_unit = request.depth_unit;
    planes.depth_unit_out = request.depth_unit_out;
    if (!ParseUnitModel(request.unit_model, &planes.model)) {
      throw InputError("--unit: expected none, rt-depth or free, got " + request.unit_model);
    }
    if (!request.camera_from_depth.empty())
      planes.camera_from_depth = ReadGivenLink(request.camera_from_depth, kCameraFromDepth, "");
    planes.significance = request.significance;
    planes.out = request.out;
    CalibratePlanesRig(planes, depth, color, out);
    return;
  }
  if (!request.depth_unit.empty() || !request.depth_unit_out.empty()) {
    throw InputError("--depth-unit: a unit is calibrated from planes alone; " + request.depth +
                     " has a laser (rt-depth calibrates the unit with it)");
  }
  // A file with a laser is parsed again strictly: every pose needs its laser points.
  ParseCorrespondences(depth_text, request.depth);
  ParseCorrespondences(color_text, request.color);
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
  const RigSolution solution = SolveRig(depth.poses, color.poses, given, options);
  out << FormatRigReport(solution);
  if (!request.out.empty()) {
    WriteFileAtomically(request.out, FormatRigYaml(solution, request.depth, request.color));
    out << "wrote " << request.out << "\n";
  }
}

}  // namespace lkcalib
