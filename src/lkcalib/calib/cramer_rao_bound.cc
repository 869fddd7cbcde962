#include "lkcalib/calib/cramer_rao_bound.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

namespace lkcalib {

void TangentBasis(const Eigen::Vector3d& n, Eigen::Vector3d* b1, Eigen::Vector3d* b2) {
  const Eigen::Vector3d helper =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  *b1 = n.cross(helper).normalized();
  *b2 = n.cross(*b1);
}

Eigen::Matrix<double, 6, 6> FisherInformation(
    const std::vector<PoseObservation>& observations, const std::vector<Plane>& true_planes,
    const RigidTransform& truth, const std::vector<double>& range_sigmas,
    const std::vector<Eigen::Matrix3d>& plane_information) {
  const int poses = static_cast<int>(observations.size());
  const bool nuisance = !plane_information.empty();
  const int size = 6 + (nuisance ? 3 * poses : 0);
  Eigen::MatrixXd full = Eigen::MatrixXd::Zero(size, size);
  size_t point = 0;
  for (int j = 0; j < poses; ++j) {
    const Plane& plane = true_planes[j];
    Eigen::Vector3d b1, b2;
    TangentBasis(plane.normal, &b1, &b2);
    for (const Eigen::Vector2d& p : observations[j].points_in_laser) {
      const double sigma = range_sigmas[point++];
      const Eigen::Vector3d u = Eigen::Vector3d(p.x(), p.y(), 0.0).normalized();
      const Eigen::Vector3d ru = truth.rotation * u;
      const double along = plane.normal.dot(ru);
      if (std::abs(along) < 1e-9 || !(sigma > 0)) continue;
      const double r = (plane.distance - plane.normal.dot(truth.translation)) / along;
      const Eigen::Vector3d q = r * ru;                        // R r u
      const Eigen::Vector3d x = q + truth.translation;         // the point in the depth frame
      Eigen::VectorXd jacobian = Eigen::VectorXd::Zero(size);  // of r
      jacobian.segment<3>(0) = -q.cross(plane.normal) / along;
      jacobian.segment<3>(3) = -plane.normal / along;
      if (nuisance) {
        jacobian(6 + 3 * j) = -b1.dot(x) / along;
        jacobian(6 + 3 * j + 1) = -b2.dot(x) / along;
        jacobian(6 + 3 * j + 2) = 1.0 / along;
      }
      full.noalias() += jacobian * jacobian.transpose() / (sigma * sigma);
    }
    if (nuisance) full.block<3, 3>(6 + 3 * j, 6 + 3 * j) += plane_information[j];
  }
  if (!nuisance) return full.topLeftCorner<6, 6>();
  // Schur complement over the planes: what the extrinsic keeps once they are unknown.
  const Eigen::MatrixXd a = full.topLeftCorner(6, 6);
  const Eigen::MatrixXd b = full.topRightCorner(6, size - 6);
  const Eigen::MatrixXd c = full.bottomRightCorner(size - 6, size - 6);
  const Eigen::LDLT<Eigen::MatrixXd> c_ldlt(c);
  return a - b * c_ldlt.solve(b.transpose());
}

bool CramerRaoTraces(const Eigen::Matrix<double, 6, 6>& information, double* rotation_trace,
                     double* translation_trace) {
  *rotation_trace = *translation_trace = 0.0;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eigen(information);
  const Eigen::Matrix<double, 6, 1>& values = eigen.eigenvalues();
  if (!(values(0) > 1e-12 * values(5)) || !std::isfinite(values(5))) return false;
  const Eigen::Matrix<double, 6, 6> bound =
      eigen.eigenvectors() * values.cwiseInverse().asDiagonal() * eigen.eigenvectors().transpose();
  *rotation_trace = bound.topLeftCorner<3, 3>().trace();
  *translation_trace = bound.bottomRightCorner<3, 3>().trace();
  return true;
}

}  // namespace lkcalib
