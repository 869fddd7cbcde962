// The two distances of a laser point from a target plane that the paper compares
// (Section 2.3), shared by the solvers' residuals and the evaluation:
//   orthogonal (Eqs. 3 and 8):  n . (R p_laser + t) - d;
//   beam (Dupont, Keriven & Fuchs, 3DIM 2005, the paper's ref. [12]): the distance along
//   the laser ray between the measured point and where the ray meets the plane. With
//   p = R p_laser + t (Eq. 2):
//     s = t                 the laser origin in the depth frame,
//     r = p - s = R p_laser the ray,
//     e = (d - n.s) / (n.r) the ray parameter where it meets the plane,
//     d_b = || p - (s + e r) || = |1 - e| ||p_laser||.
//   The paper prints s = R t and d_b = ||p - s + r e||: both are misprints (with its own
//   Eq. 2 the laser origin is t, and the point on the plane is s + e r).
// Both are written for any scalar type so that Ceres can differentiate them. The beam
// value is signed, (1 - e) ||p_laser|| = ||p_laser|| (n.p - d) / (n.r), whose absolute
// value is d_b; signed, so a squared cost has no kink at zero.
#pragma once

#include <Eigen/Core>

namespace lkcalib {

// Denominators |n.r| below this (metres) mean a ray almost parallel to the plane; the
// beam distance is then reported as not computable instead of dividing by nearly zero.
constexpr double kMinBeamIncidence = 1e-9;

template <typename T>
T OrthogonalDistance(const Eigen::Matrix<T, 3, 3>& rotation,
                     const Eigen::Matrix<T, 3, 1>& translation, const Eigen::Vector3d& normal,
                     double distance, const Eigen::Vector2d& point_in_laser) {
  const Eigen::Matrix<T, 3, 1> point(T(point_in_laser.x()), T(point_in_laser.y()), T(0.0));
  return normal.cast<T>().dot(rotation * point + translation) - T(distance);
}

// False when the ray is parallel to the plane (no beam distance).
template <typename T>
bool BeamDistance(const Eigen::Matrix<T, 3, 3>& rotation, const Eigen::Matrix<T, 3, 1>& translation,
                  const Eigen::Vector3d& normal, double distance,
                  const Eigen::Vector2d& point_in_laser, T* beam_distance) {
  using std::abs;
  const Eigen::Matrix<T, 3, 1> point(T(point_in_laser.x()), T(point_in_laser.y()), T(0.0));
  const Eigen::Matrix<T, 3, 1> ray = rotation * point;
  const T along_normal = normal.cast<T>().dot(ray);
  if (abs(along_normal) < T(kMinBeamIncidence)) return false;
  const T orthogonal = normal.cast<T>().dot(ray + translation) - T(distance);
  *beam_distance = T(point_in_laser.norm()) * orthogonal / along_normal;
  return true;
}

}  // namespace lkcalib
