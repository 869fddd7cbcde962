// `lkcalib-prior/1`: a nominal extrinsic and how well it is known (geometry/transform_prior.h).
//   format: lkcalib-prior/1
//   parent_frame: camera            # optional: the calibration's parent (depth or camera)
//   child_frame: laser              # optional, laser
//   R: [9 values, row-major]        # the child's pose in the parent: p_parent = R p_child + t
//   t: [tx, ty, tz]                 # m
//   sigma_t_m: [sx, sy, sz]         # 1-sigma along the parent's x, y, z, m, > 0
//   sigma_rot_deg: [rx, ry, rz]     # 1-sigma about the parent's x, y, z, deg, > 0
//   source: "URDF of the robot"     # optional, free text
// Every problem is a one-line InputError naming the file and the field.
#pragma once

#include <string>

#include "lkcalib/geometry/transform_prior.h"

namespace lkcalib {

struct PriorFile {
  TransformPrior prior;
  std::string parent_frame;  // "" when the file does not say
  std::string note;          // the file's `source`
};

PriorFile ReadPriorFile(const std::string& path);
PriorFile ParsePriorFile(const std::string& text, const std::string& path);

}  // namespace lkcalib
