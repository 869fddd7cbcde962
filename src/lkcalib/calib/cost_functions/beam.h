// The beam metric of Dupont, Keriven & Fuchs (3DIM 2005), the paper's ref. [12]: the
// distance along the laser ray between the measured point and where the ray meets the
// target plane. With p = R p_laser + t (Eq. 2):
//   s = t                 the laser origin in the depth frame,
//   r = p - s = R p_laser the ray,
//   e = (d - n.s) / (n.r) the ray parameter where it meets the plane,
//   d_b = || p - (s + e r) || = |1 - e| ||p_laser||.
// The paper prints s = R t and d_b = ||p - s + r e||: both are misprints (with its own
// Eq. 2 the laser origin is t, and the point on the plane is s + e r).
// The residual used here is the signed (1 - e) ||p_laser|| = ||p_laser|| (n.p - d) / (n.r),
// whose absolute value is d_b; signed, so the cost has no kink at zero.
#pragma once

#include <ceres/autodiff_cost_function.h>
#include <ceres/dynamic_autodiff_cost_function.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace lkcalib {

// Denominators |n.r| below this (metres) mean a ray almost parallel to the plane; the
// residual is then reported as not computable instead of dividing by nearly zero.
constexpr double kMinBeamIncidence = 1e-9;

template <typename T>
bool BeamResidualValue(const Eigen::Matrix<T, 3, 3>& rotation,
                       const Eigen::Matrix<T, 3, 1>& translation, const Eigen::Vector3d& normal,
                       double distance, const Eigen::Vector2d& point_in_laser, T* residual) {
  using std::abs;
  const Eigen::Matrix<T, 3, 1> point(T(point_in_laser.x()), T(point_in_laser.y()), T(0.0));
  const Eigen::Matrix<T, 3, 1> ray = rotation * point;
  const T along_normal = normal.cast<T>().dot(ray);
  if (abs(along_normal) < T(kMinBeamIncidence)) return false;
  const T orthogonal = normal.cast<T>().dot(ray + translation) - T(distance);
  residual[0] = T(point_in_laser.norm()) * orthogonal / along_normal;
  return true;
}

struct BeamResidual {
  BeamResidual(const Eigen::Vector3d& normal, double distance,
               const Eigen::Vector2d& point_in_laser)
      : normal(normal), distance(distance), point_in_laser(point_in_laser) {}

  template <typename T>
  bool operator()(const T* const rotation_xyzw, const T* const translation, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> rotation(rotation_xyzw);
    return BeamResidualValue<T>(rotation.toRotationMatrix(),
                                Eigen::Map<const Eigen::Matrix<T, 3, 1>>(translation), normal,
                                distance, point_in_laser, residual);
  }

  static ceres::CostFunction* Create(const Eigen::Vector3d& normal, double distance,
                                     const Eigen::Vector2d& point_in_laser) {
    return new ceres::AutoDiffCostFunction<BeamResidual, /*residuals=*/1, /*rotation=*/4,
                                           /*translation=*/3>(
        new BeamResidual(normal, distance, point_in_laser));
  }

  const Eigen::Vector3d normal;
  const double distance;
  const Eigen::Vector2d point_in_laser;
};

// The beam residuals of all the laser points of one pose in one cost function: one
// residual block a pose instead of one a point (Ceres' per-block overhead dominates
// otherwise). Same values and derivatives as BeamResidual, point by point.
struct BeamPoseResidual {
  BeamPoseResidual(const Eigen::Vector3d& normal, double distance,
                   std::vector<Eigen::Vector2d> points_in_laser)
      : normal(normal), distance(distance), points_in_laser(std::move(points_in_laser)) {}

  template <typename T>
  bool operator()(T const* const* parameters, T* residuals) const {
    const Eigen::Map<const Eigen::Quaternion<T>> rotation(parameters[0]);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> translation(parameters[1]);
    const Eigen::Matrix<T, 3, 3> rotation_matrix = rotation.toRotationMatrix();
    for (size_t i = 0; i < points_in_laser.size(); ++i) {
      if (!BeamResidualValue<T>(rotation_matrix, translation, normal, distance, points_in_laser[i],
                                residuals + i)) {
        return false;
      }
    }
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector3d& normal, double distance,
                                     const std::vector<Eigen::Vector2d>& points_in_laser) {
    auto* cost = new ceres::DynamicAutoDiffCostFunction<BeamPoseResidual, /*stride=*/7>(
        new BeamPoseResidual(normal, distance, points_in_laser));
    cost->AddParameterBlock(4);  // rotation, Eigen quaternion (x, y, z, w)
    cost->AddParameterBlock(3);  // translation
    cost->SetNumResiduals(static_cast<int>(points_in_laser.size()));
    return cost;
  }

  const Eigen::Vector3d normal;
  const double distance;
  const std::vector<Eigen::Vector2d> points_in_laser;
};

}  // namespace lkcalib
