// `lkcalib rig` on a capture without a laser (correspondence files of planes only, from
// `extract` and `extract --camera color`): camera_from_depth and the depth unit's correction
// from the boards both cameras saw (calib/depth_unit_registration.h), a given
// camera_from_depth tested against them (the Kinect toolbox's dR, dt with its stated err_*),
// written as `lkcalib-rig/1` with camera_from_depth and `depth_unit_correction`, and the
// corrected unit as `lkcalib-depth-unit/1` (`--depth-unit-out`) when the unit the depth planes
// were made with is given (`--depth-unit`).
#pragma once

#include <ostream>
#include <string>

#include "lkcalib/calib/depth_unit_registration.h"
#include "lkcalib/calib/rig.h"
#include "lkcalib/io/correspondences.h"

namespace lkcalib {

struct PlanesRigRequest {
  std::string depth_file, color_file;  // for messages and the output
  std::string depth_unit;              // the unit the depth planes were made with (optional)
  std::string depth_unit_out;          // where to write the corrected unit (needs depth_unit)
  UnitModel model = UnitModel::kRtDepth;
  std::optional<GivenLink> camera_from_depth;  // to test
  double significance = 0.01;
  std::string out;  // lkcalib-rig/1; empty: nothing written
};

struct PlanesRigSolution {
  UnitRegistration registration;
  std::optional<LinkDifference> given;  // the given camera_from_depth - ours
  int depth_poses = 0, color_poses = 0;
  double baseline_focal = 0.0;  // b fx of the depth planes' unit, 0 when the file has none
  std::string verdict;
};

// InputError, with nothing written, on bad input or planes that cannot determine the model.
PlanesRigSolution CalibratePlanesRig(const PlanesRigRequest& request,
                                     const CorrespondenceSet& depth, const CorrespondenceSet& color,
                                     std::ostream& out);

// The lkcalib-rig/1 text of a planes-only rig.
std::string FormatPlanesRigYaml(const PlanesRigSolution& s, const PlanesRigRequest& request);

}  // namespace lkcalib
