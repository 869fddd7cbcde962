// Orthogonal point-to-plane residual of the paper's Eqs. (3) and (8):
// r = n . (R p_laser + t) - d, the signed distance of the laser point, mapped to the
// depth frame, from the target plane.
#pragma once

#include <ceres/autodiff_cost_function.h>
#include <ceres/rotation.h>

#include <Eigen/Core>

#include "lkcalib/calib/pose_compression.h"
#include "lkcalib/geometry/laser_plane_distance.h"

namespace lkcalib {

// Parameters: rotation as an Eigen quaternion (x, y, z, w), translation (3).
struct OrthogonalResidual {
  OrthogonalResidual(const Eigen::Vector3d& normal, double distance,
                     const Eigen::Vector2d& point_in_laser)
      : normal(normal), distance(distance), point_in_laser(point_in_laser) {}

  template <typename T>
  bool operator()(const T* const rotation_xyzw, const T* const translation, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> rotation(rotation_xyzw);
    residual[0] = OrthogonalDistance<T>(rotation.toRotationMatrix(),
                                        Eigen::Map<const Eigen::Matrix<T, 3, 1>>(translation),
                                        normal, distance, point_in_laser);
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

// Eq. (8) for one laser point: the rotation fixed (used with a robust loss, which needs
// one residual a point).
struct OrthogonalTranslationResidual {
  OrthogonalTranslationResidual(const Eigen::Vector3d& normal, double distance,
                                const Eigen::Vector2d& point_in_laser,
                                const Eigen::Matrix3d& rotation)
      : normal(normal), distance(distance), point_in_laser(point_in_laser), rotation(rotation) {}

  template <typename T>
  bool operator()(const T* const translation, T* residual) const {
    residual[0] = OrthogonalDistance<T>(rotation.cast<T>(),
                                        Eigen::Map<const Eigen::Matrix<T, 3, 1>>(translation),
                                        normal, distance, point_in_laser);
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector3d& normal, double distance,
                                     const Eigen::Vector2d& point_in_laser,
                                     const Eigen::Matrix3d& rotation) {
    return new ceres::AutoDiffCostFunction<OrthogonalTranslationResidual, /*residuals=*/1,
                                           /*translation=*/3>(
        new OrthogonalTranslationResidual(normal, distance, point_in_laser, rotation));
  }

  const Eigen::Vector3d normal;
  const double distance;
  const Eigen::Vector2d point_in_laser;
  const Eigen::Matrix3d rotation;
};

// All the orthogonal residuals of one pose at once, compressed to three
// (pose_compression.h): R_qr [(R^T n)_x, (R^T n)_y, n . t] - d Q^T 1. Its squared norm is
// the pose's sum of squared orthogonal residuals minus a constant.
struct OrthogonalPoseResidual {
  explicit OrthogonalPoseResidual(const CompressedPose& pose) : pose(pose) {}

  template <typename T>
  bool operator()(const T* const rotation_xyzw, const T* const translation, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> rotation(rotation_xyzw);
    const Eigen::Matrix<T, 3, 1> normal = pose.normal.cast<T>();
    const Eigen::Matrix<T, 3, 1> normal_in_laser = rotation.conjugate() * normal;
    const Eigen::Matrix<T, 3, 1> h_transpose_n(
        normal_in_laser.x(), normal_in_laser.y(),
        normal.dot(Eigen::Map<const Eigen::Matrix<T, 3, 1>>(translation)));
    Eigen::Map<Eigen::Matrix<T, 3, 1>> out(residual);
    out =
        pose.r_factor.cast<T>() * h_transpose_n - T(pose.distance) * pose.projected_ones.cast<T>();
    return true;
  }

  static ceres::CostFunction* Create(const CompressedPose& pose) {
    return new ceres::AutoDiffCostFunction<OrthogonalPoseResidual, /*residuals=*/3,
                                           /*rotation=*/4, /*translation=*/3>(
        new OrthogonalPoseResidual(pose));
  }

  const CompressedPose pose;
};

// Eq. (8) for one pose, compressed: the rotation fixed, so R^T n is a constant.
struct OrthogonalPoseTranslationResidual {
  OrthogonalPoseTranslationResidual(const CompressedPose& pose, const Eigen::Matrix3d& rotation)
      : pose(pose), normal_in_laser(rotation.transpose() * pose.normal) {}

  template <typename T>
  bool operator()(const T* const translation, T* residual) const {
    const Eigen::Matrix<T, 3, 1> h_transpose_n(
        T(normal_in_laser.x()), T(normal_in_laser.y()),
        pose.normal.cast<T>().dot(Eigen::Map<const Eigen::Matrix<T, 3, 1>>(translation)));
    Eigen::Map<Eigen::Matrix<T, 3, 1>> out(residual);
    out =
        pose.r_factor.cast<T>() * h_transpose_n - T(pose.distance) * pose.projected_ones.cast<T>();
    return true;
  }

  static ceres::CostFunction* Create(const CompressedPose& pose, const Eigen::Matrix3d& rotation) {
    return new ceres::AutoDiffCostFunction<OrthogonalPoseTranslationResidual, /*residuals=*/3,
                                           /*translation=*/3>(
        new OrthogonalPoseTranslationResidual(pose, rotation));
  }

  const CompressedPose pose;
  const Eigen::Vector3d normal_in_laser;
};

}  // namespace lkcalib
