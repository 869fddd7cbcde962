// Eq. (5) compressed to three rows a pose. With the pose's homogeneous laser points
// P = [p~_1 ... p~_n]^T = Q R (thin QR, R 3x3 upper triangular),
//   sum_i (n^T H p~_i - d)^2 = || R (H^T n) - d Q^T 1_n ||^2 + d^2 (n - ||Q^T 1_n||^2),
// and H^T n = [r1 . n, r2 . n, t . n] with H = [r1 r2 t]. The orthogonal cost of the
// linear, t and rt solvers is therefore exactly a 3-residual-a-pose least-squares
// problem, whatever the number of points: same minimiser, same J^T J.
#pragma once

#include <Eigen/Core>

#include "lkcalib/calib/solver.h"

namespace lkcalib {

struct CompressedPose {
  Eigen::Matrix3d r_factor = Eigen::Matrix3d::Zero();        // R of the thin QR of P
  Eigen::Vector3d projected_ones = Eigen::Vector3d::Zero();  // Q^T 1_n
  double constant = 0.0;  // d^2 (n - ||Q^T 1_n||^2), the part no H can remove
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double distance = 0.0;
};

CompressedPose CompressPose(const PoseObservation& pose);

}  // namespace lkcalib
