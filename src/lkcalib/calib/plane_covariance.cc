#include "lkcalib/calib/plane_covariance.h"

namespace lkcalib {

LaserResidual LaserResidualAt(const PoseObservation& pose, const Eigen::Vector2d& point,
                              const RigidTransform& x) {
  const Eigen::Vector3d& n = pose.plane_in_camera.normal;
  const Eigen::Vector3d rotated = x.rotation * LiftLaserPoint(point);
  LaserResidual residual;
  residual.r = n.dot(rotated + x.translation) - pose.plane_in_camera.distance;
  residual.j << rotated.cross(n), n;
  residual.b << (rotated + x.translation).transpose(), -1.0;
  return residual;
}

bool HasPlaneCovariance(const std::vector<PoseObservation>& observations) {
  for (const PoseObservation& pose : observations) {
    if (pose.plane_covariance) return true;
  }
  return false;
}

Eigen::Matrix<double, 6, 6> LaserInformation(const std::vector<PoseObservation>& observations,
                                             const RigidTransform& x) {
  Eigen::Matrix<double, 6, 6> h = Eigen::Matrix<double, 6, 6>::Zero();
  for (const PoseObservation& pose : observations) {
    for (const Eigen::Vector2d& p : pose.points_in_laser) {
      const LaserResidual residual = LaserResidualAt(pose, p, x);
      h += residual.j * residual.j.transpose();
    }
  }
  return h;
}

Eigen::Matrix<double, 6, 6> PlaneErrorCovariance(const std::vector<PoseObservation>& observations,
                                                 const RigidTransform& x,
                                                 const Eigen::Matrix<double, 6, 6>& h_inverse,
                                                 double weight) {
  Eigen::Matrix<double, 6, 6> sum = Eigen::Matrix<double, 6, 6>::Zero();
  for (const PoseObservation& pose : observations) {
    if (!pose.plane_covariance) continue;
    Eigen::Matrix<double, 6, 4> jtb = Eigen::Matrix<double, 6, 4>::Zero();
    for (const Eigen::Vector2d& p : pose.points_in_laser) {
      const LaserResidual residual = LaserResidualAt(pose, p, x);
      jtb += residual.j * residual.b;
    }
    const Eigen::Matrix<double, 6, 4> move = h_inverse * (weight * jtb);
    sum += move * *pose.plane_covariance * move.transpose();
  }
  return sum;
}

}  // namespace lkcalib
