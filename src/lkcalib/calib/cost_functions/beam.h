// Ceres residuals of the beam metric (Dupont et al., the paper's ref. [12]; the distance
// itself, and the paper's misprints, are in geometry/laser_plane_distance.h): one a laser
// point, or all the points of a pose in one block.
#pragma once

#include <ceres/autodiff_cost_function.h>
#include <ceres/dynamic_autodiff_cost_function.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "lkcalib/geometry/laser_plane_distance.h"

namespace lkcalib {

struct BeamResidual {
  BeamResidual(const Eigen::Vector3d& normal, double distance,
               const Eigen::Vector2d& point_in_laser)
      : normal(normal), distance(distance), point_in_laser(point_in_laser) {}

  template <typename T>
  bool operator()(const T* const rotation_xyzw, const T* const translation, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> rotation(rotation_xyzw);
    return BeamDistance<T>(rotation.toRotationMatrix(),
                           Eigen::Map<const Eigen::Matrix<T, 3, 1>>(translation), normal, distance,
                           point_in_laser, residual);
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
      if (!BeamDistance<T>(rotation_matrix, translation, normal, distance, points_in_laser[i],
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
