// The correspondence file `lkcalib-correspondences/1` (docs/design.md): per pose, the target
// plane in a named camera frame and the laser points on the target, the input of the
// paper's Eq. (4). Read strictly: every problem is an InputError naming the file, the pose
// id and the field. `frame_plane: depth` (the default) is the depth camera's frame;
// `frame_plane: camera` a colour camera's (e.g. planes from a chessboard's pose). With
// `camera_from_depth: {R, t}` such planes are mapped into the depth frame on reading and
// the calibration is depth_from_laser; without it they stay in the colour camera's frame
// and the calibration is camera_from_laser (the solvers are the same: Eq. 3 holds in any
// camera frame).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lkcalib/correspondences/pose_observation.h"
#include "lkcalib/geometry/rigid_transform.h"
#include "lkcalib/sensor/depth_image.h"

namespace lkcalib {

struct CorrespondenceSet {
  std::vector<PoseObservation> poses;  // planes in CameraFrame()
  // What the file said: `depth`, or `camera` (with the camera_from_depth used to map them
  // into the depth frame, when given).
  std::string frame_plane = "depth";
  std::optional<RigidTransform> camera_from_depth;
  // The frame the planes of `poses` are in: `depth`, or `camera` when a colour camera's
  // planes came without camera_from_depth. The calibration is `<CameraFrame()>_from_laser`.
  std::string CameraFrame() const {
    return frame_plane == "camera" && !camera_from_depth ? "camera" : "depth";
  }
  std::string TransformName() const { return CameraFrame() + "_from_laser"; }
  // The depth camera's nominal intrinsics the planes' depth was converted with,
  // `depth_camera: {fx, fy, cx, cy, baseline}` (optional; written by `extract`): what
  // `rt-depth` needs to model the camera's own error (geometry/depth_correction.h).
  std::optional<DepthIntrinsics> depth_camera;
};

// b fx of the depth_camera block, what rt-depth needs (SolverOptions::depth_unit); 0 when the
// file has no block or no baseline.
inline double NominalBaselineFocal(const CorrespondenceSet& set) {
  return set.depth_camera ? set.depth_camera->baseline * set.depth_camera->fx : 0.0;
}

inline constexpr char kCorrespondenceFormat[] = "lkcalib-correspondences/1";

// `planes_only`: a pose may have no laser points (`laser_points: []`, what extract writes for
// a capture without a laser; lkcalib rig reads such files). Otherwise every pose needs 2.
CorrespondenceSet ReadCorrespondences(const std::string& path, bool planes_only = false);
CorrespondenceSet ParseCorrespondences(const std::string& text, const std::string& source,
                                       bool planes_only = false);

// YAML text with every number printed to round-trip exactly; planes in CameraFrame().
std::string FormatCorrespondences(const CorrespondenceSet& set);
void WriteCorrespondences(const std::string& path, const CorrespondenceSet& set);

}  // namespace lkcalib
