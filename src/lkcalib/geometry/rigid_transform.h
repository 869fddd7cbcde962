// Rigid transforms with the frames in the name: depth_from_laser maps a point in the
// laser frame to the depth frame, p_depth = R * p_laser + t (the paper's Eq. 2).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace lkcalib {

struct RigidTransform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d operator*(const Eigen::Vector3d& point) const {
    return rotation * point + translation;
  }
  // a_from_c = a_from_b * b_from_c.
  RigidTransform operator*(const RigidTransform& other) const {
    RigidTransform composed;
    composed.rotation = rotation * other.rotation;
    composed.translation = rotation * other.translation + translation;
    return composed;
  }
  RigidTransform Inverse() const {
    RigidTransform inverse;
    inverse.rotation = rotation.transpose();
    inverse.translation = -(inverse.rotation * translation);
    return inverse;
  }
};

// A point of the laser scan plane (z = 0 in the laser frame) lifted to 3-D.
inline Eigen::Vector3d LiftLaserPoint(const Eigen::Vector2d& point_in_laser) {
  return {point_in_laser.x(), point_in_laser.y(), 0.0};
}

// Closest rotation to an arbitrary 3x3 matrix in the Frobenius norm, R = U V^T from the
// SVD (Golub & Van Loan, the paper's ref. [11]), with the det = +1 guard: when U V^T is a
// reflection, the sign of the last singular direction is flipped.
Eigen::Matrix3d ProjectToRotation(const Eigen::Matrix3d& matrix);

// Angle of the rotation taking a to b, radians in [0, pi].
double RotationAngleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

// [v]x, the cross-product matrix: Skew(v) w = v x w.
Eigen::Matrix3d Skew(const Eigen::Vector3d& v);
// The rotation of the rotation vector w (angle |w| about w / |w|, Rodrigues), and its
// inverse, the rotation vector of R (angle in [0, pi]): the left perturbations the
// solvers and the board pose take their steps and covariances in (exp([w]x) R).
Eigen::Matrix3d ExpRotation(const Eigen::Vector3d& w);
Eigen::Vector3d LogRotation(const Eigen::Matrix3d& rotation);

}  // namespace lkcalib
