#include "lkcalib/calib/plane_covariance.h"

namespace lkcalib {

namespace {

// A laser point's residual row in (w, t) and in the plane (n, d).
void Rows(const PoseObservation& pose, const Eigen::Vector2d& p, const RigidTransform& x,
          Eigen::Matrix<double, 6, 1>* j, Eigen::Matrix<double, 1, 4>* b) {
  const Eigen::Vector3d& n = pose.plane_in_camera.normal;
  const Eigen::Vector3d rotated = x.rotation * LiftLaserPoint(p);
  *j << rotated.cross(n), n;
  *b << (rotated + x.translation).transpose(), -1.0;
}

}  // namespace

Eigen::Matrix<double, 6, 6> LaserInformation(const std::vector<PoseObservation>& observations,
                                             const RigidTransform& x) {
  Eigen::Matrix<double, 6, 6> h = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> j;
  Eigen::Matrix<double, 1, 4> b;
  for (const PoseObservation& pose : observations) {
    for (const Eigen::Vector2d& p : pose.points_in_laser) {
      Rows(pose, p, x, &j, &b);
      h += j * j.transpose();
    }
  }
  return h;
}

Eigen::Matrix<double, 6, 6> PlaneErrorCovariance(const std::vector<PoseObservation>& observations,
                                                 const RigidTransform& x,
                                                 const Eigen::Matrix<double, 6, 6>& h_inverse,
                                                 double weight) {
  Eigen::Matrix<double, 6, 6> sum = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> j;
  Eigen::Matrix<double, 1, 4> b;
  for (const PoseObservation& pose : observations) {
    if (!pose.plane_covariance) continue;
    Eigen::Matrix<double, 6, 4> jtb = Eigen::Matrix<double, 6, 4>::Zero();
    for (const Eigen::Vector2d& p : pose.points_in_laser) {
      Rows(pose, p, x, &j, &b);
      jtb += j * b;
    }
    const Eigen::Matrix<double, 6, 4> move = h_inverse * (weight * jtb);
    sum += move * *pose.plane_covariance * move.transpose();
  }
  return sum;
}

}  // namespace lkcalib
