// `lkcalib rig`: the depth camera's and the colour camera's correspondences of the same board
// poses (extract, extract --camera color) into one rig (calib/rig.h): the three links
// jointly, each from its own data, the loop between them, and each link given from a file
// tested against its data; written as `lkcalib-rig/1` (eval/rig_report.h).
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
  double significance = RigOptions().significance;
  std::string out;  // lkcalib-rig/1; empty: nothing written
};

// InputError, with nothing written, on bad input or a block that cannot give its link.
RigSolution CalibrateRig(const RigRequest& request, std::ostream& out);

}  // namespace lkcalib
