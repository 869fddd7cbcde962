// Orthogonal point-to-plane residual of the paper's Eqs. (3) and (8):
// r = n . (R p_laser + t) - d, the signed distance of the laser point, mapped to the
// depth frame, from the target plane.
#pragma once

#include <ceres/autodiff_cost_function.h>
#include <ceres/rotation.h>

#include <Eigen/Core>

namespace lkcalib {

// Parameters: rotation as an Eigen quaternion (x, y, z, w), translation (3).
struct OrthogonalResidual {
  OrthogonalResidual(const Eigen::Vector3d& normal, double distance,
                     const Eigen::Vector2d& point_in_laser)
      : normal(normal), distance(distance), point_in_laser(point_in_laser) {}

  template <typename T>
  bool operator()(const T* const rotation_xyzw, const T* const translation, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> rotation(rotation_xyzw);
    const Eigen::Matrix<T, 3, 1> point(T(point_in_laser.x()), T(point_in_laser.y()), T(0.0));
    const Eigen::Matrix<T, 3, 1> point_in_depth =
        rotation * point + Eigen::Map<const Eigen::Matrix<T, 3, 1>>(translation);
    residual[0] = normal.cast<T>().dot(point_in_depth) - T(distance);
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector3d& normal, double distance,
                                     const Eigen::Vector2d& point_in_laser) {
    return new ceres::AutoDiffCostFunction<OrthogonalResidual, /*residuals=*/1,
                                           /*rotation=*/4, /*translation=*/3>(
        new OrthogonalResidual(normal, distance, point_in_laser));
  }

  const Eigen::Vector3d normal;
  const double distance;
  const Eigen::Vector2d point_in_laser;
};

// Eq. (8): the same residual with the rotation held fixed, translation only.
struct OrthogonalTranslationResidual {
  OrthogonalTranslationResidual(const Eigen::Vector3d& normal, double distance,
                                const Eigen::Vector3d& rotated_point)
      : normal(normal), distance(distance), rotated_point(rotated_point) {}

  template <typename T>
  bool operator()(const T* const translation, T* residual) const {
    const Eigen::Matrix<T, 3, 1> point_in_depth =
        rotated_point.cast<T>() + Eigen::Map<const Eigen::Matrix<T, 3, 1>>(translation);
    residual[0] = normal.cast<T>().dot(point_in_depth) - T(distance);
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector3d& normal, double distance,
                                     const Eigen::Vector3d& rotated_point) {
    return new ceres::AutoDiffCostFunction<OrthogonalTranslationResidual, /*residuals=*/1,
                                           /*translation=*/3>(
        new OrthogonalTranslationResidual(normal, distance, rotated_point));
  }

  const Eigen::Vector3d normal;
  const double distance;
  const Eigen::Vector3d rotated_point;  // R * p_laser, R fixed
};

}  // namespace lkcalib
