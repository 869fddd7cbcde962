// `lkcalib rig`: the depth camera's and the colour camera's correspondences of the same board
// poses (extract, extract --camera color) into one rig (calib/rig.h): the three links
// jointly, each from its own data, the loop between them, and each link given from a file
// tested against its data; written as `lkcalib-rig/1` (eval/rig_report.h). Files of planes
// only (a capture without a laser) give camera_from_depth and the depth unit's correction
// instead (pipeline/calibrate_planes_rig.h).
#pragma once

#include <ostream>
#include <string>

#include "lkcalib/calib/rig.h"

namespace lkcalib {

struct RigRequest {
  std::string depth;  // lkcalib-correspondences/1, planes in the depth frame
  std::string color;  // lkcalib-correspondences/1, frame_plane: camera, no camera_from_depth
  // Links given from elsewhere, to test: a file with `<link>: {R, t}` at its top level (a
  // ground truth, a rig file, a factory calibration), or for the laser's links an
  // lkcalib-calibration/1 whose parent_frame matches, its method `method`.
  std::string depth_from_laser;
  std::string camera_from_depth;
  std::string camera_from_laser;
  std::string method = "rt";
  // Planes only: the unit the depth planes were made with, where to write it corrected, and
  // which of its parameters to estimate (calib/depth_unit_registration.h).
  std::string depth_unit, depth_unit_out;
  std::string unit_model = "rt-depth";
  double significance = RigOptions().significance;
  std::string out;  // lkcalib-rig/1; empty: nothing written
};

// InputError, with nothing written, on bad input or a block that cannot give its link.
void CalibrateRig(const RigRequest& request, std::ostream& out);

}  // namespace lkcalib
