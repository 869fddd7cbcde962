// `lkcalib plan`'s driver: where to hold the board next (calib/pose_planning.h), from the
// poses taken so far (the first K of a correspondence file; K = 0 plans a whole capture
// before the first pose), at the rig's current estimate: a calibration file's method, else
// rt on the poses, else the sensors taken to face the same way.
#pragma once

#include <array>
#include <ostream>
#include <string>

namespace lkcalib {

struct PlanCaptureOptions {
  std::string correspondences;  // lkcalib-correspondences/1, or empty
  std::string rig;              // lkcalib-calibration/1 whose `method` is the estimate, or empty
  std::string method = "rt";
  std::string model = "rt";      // rt, or rt-depth: the depth unit's two parameters too
  int poses = -1;                // the first K poses (-1: all; 0: plan a whole capture)
  int count = 1;                 // poses to suggest (with poses = 0 and count 1: at most 20)
  double target_sigma_mm = 5.0;  // with poses = 0: stop at this translation 1-sigma
  std::array<double, 2> board{0.8, 0.8};  // m
  std::array<int, 2> image{640, 480};     // the depth image, px
};

// Prints the estimate, the 1-sigma now and each suggested pose with the 1-sigma after it.
// InputError on a bad option or file.
void PlanCapture(const PlanCaptureOptions& options, std::ostream& out);

}  // namespace lkcalib
