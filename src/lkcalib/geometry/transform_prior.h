// What is known of an extrinsic before the data (a CAD drawing, a URDF, a tape measure):
// the nominal child pose in the parent, `p_parent = R p_child + t` as in a calibration
// file, with independent Gaussian 1-sigmas of the translation along the parent's axes and
// of the rotation about them (the left perturbation R = exp([w]x) R_nominal, w in the
// parent's frame: the calibration file's `rx ry rz` covariance layout). A free direction
// takes a large sigma, a measured one a small sigma. The file form is io/prior_file.h.
#pragma once

#include <Eigen/Core>
#include <string>

#include "lkcalib/geometry/rigid_transform.h"

namespace lkcalib {

struct TransformPrior {
  RigidTransform parent_from_child;
  Eigen::Vector3d sigma_translation = Eigen::Vector3d::Constant(1.0);  // m, along x y z
  Eigen::Vector3d sigma_rotation = Eigen::Vector3d::Constant(1.0);     // rad, about x y z
  std::string source;                                                  // the file, for reports
};

}  // namespace lkcalib
