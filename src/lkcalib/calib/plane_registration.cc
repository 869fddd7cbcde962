#include "lkcalib/calib/plane_registration.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "lkcalib/common/format.h"

namespace lkcalib {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;
// The sigmas' floor, so that exact (noise-free) pairs still weight finitely.
constexpr double kMinSigma = 1e-12;

struct Sigmas {
  double normal = 0.0;
  double distance = 0.0;
};

Sigmas SigmasAt(const std::vector<PlanePair>& pairs, const RigidTransform& b_from_a) {
  double normal_sum = 0.0;
  double distance_sum = 0.0;
  for (const PlanePair& pair : pairs) {
    Eigen::Matrix<double, 4, 6> jacobian;
    Eigen::Vector4d residual;
    PlanePairJacobian(pair, b_from_a, &jacobian, &residual);
    normal_sum += residual.head<3>().squaredNorm();
    distance_sum += residual(3) * residual(3);
  }
  const double m = static_cast<double>(pairs.size());
  return {std::max(std::sqrt(normal_sum / (2.0 * m - 3.0)), kMinSigma),
          std::max(std::sqrt(distance_sum / (m - 3.0)), kMinSigma)};
}

// J^T W J and J^T W r with W = diag(1/s_n^2 x3, 1/s_d^2).
void NormalEquations(const std::vector<PlanePair>& pairs, const RigidTransform& b_from_a,
                     const Sigmas& sigmas, Eigen::Matrix<double, 6, 6>* h,
                     Eigen::Matrix<double, 6, 1>* g) {
  h->setZero();
  g->setZero();
  const Eigen::Vector4d weights(
      1.0 / (sigmas.normal * sigmas.normal), 1.0 / (sigmas.normal * sigmas.normal),
      1.0 / (sigmas.normal * sigmas.normal), 1.0 / (sigmas.distance * sigmas.distance));
  for (const PlanePair& pair : pairs) {
    Eigen::Matrix<double, 4, 6> jacobian;
    Eigen::Vector4d residual;
    PlanePairJacobian(pair, b_from_a, &jacobian, &residual);
    *h += jacobian.transpose() * weights.asDiagonal() * jacobian;
    *g += jacobian.transpose() * weights.asDiagonal() * residual;
  }
}

}  // namespace

void PlanePairJacobian(const PlanePair& pair, const RigidTransform& b_from_a,
                       Eigen::Matrix<double, 4, 6>* jacobian, Eigen::Vector4d* residual) {
  const Eigen::Vector3d mapped = b_from_a.rotation * pair.in_a.normal;
  residual->head<3>() = mapped - pair.in_b.normal;
  (*residual)(3) = pair.in_a.distance + mapped.dot(b_from_a.translation) - pair.in_b.distance;
  // d(exp([w]x) n)/dw = -[n]x; d(n . t)/dw = (n x t)^T.
  jacobian->setZero();
  jacobian->topLeftCorner<3, 3>() = -Skew(mapped);
  jacobian->block<1, 3>(3, 0) = mapped.cross(b_from_a.translation).transpose();
  jacobian->block<1, 3>(3, 3) = mapped.transpose();
}

PlanePairResidual PlanePairResidualAt(const PlanePair& pair, const RigidTransform& b_from_a) {
  const Eigen::Vector3d mapped = b_from_a.rotation * pair.in_a.normal;
  return {std::atan2(mapped.cross(pair.in_b.normal).norm(), mapped.dot(pair.in_b.normal)),
          pair.in_a.distance + mapped.dot(b_from_a.translation) - pair.in_b.distance};
}

std::optional<PlaneRegistration> RegisterPlanes(const std::vector<PlanePair>& pairs,
                                                double min_normal_spread_deg,
                                                std::string* failure) {
  if (pairs.size() < 4) {
    *failure = std::to_string(pairs.size()) +
               " plane(s) seen by both cameras; the transform between them needs 4 (3 for the "
               "translation, one more for its uncertainty)";
    return std::nullopt;
  }
  Eigen::Matrix3d normal_moments = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d correlation = Eigen::Matrix3d::Zero();  // sum n_b n_a^T
  for (const PlanePair& pair : pairs) {
    normal_moments += pair.in_a.normal * pair.in_a.normal.transpose();
    correlation += pair.in_b.normal * pair.in_a.normal.transpose();
  }
  const Eigen::Vector3d spread =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(normal_moments / pairs.size())
          .eigenvalues()
          .cwiseMax(0.0)
          .cwiseSqrt();
  if (spread(0) < std::sin(min_normal_spread_deg * kDegree)) {
    *failure = "the " + std::to_string(pairs.size()) +
               " planes' normals do not span 3-D (their rms out-of-plane component is " +
               Fixed(spread(0), 4) + ", below sin " + Fixed(min_normal_spread_deg, 1) +
               " deg): the translation along their common plane's normal is not determined";
    return std::nullopt;
  }
  // Kabsch: R = U diag(1, 1, det(U V^T)) V^T of sum n_b n_a^T.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(correlation,
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d sign = Eigen::Matrix3d::Identity();
  sign(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  RigidTransform b_from_a;
  b_from_a.rotation = svd.matrixU() * sign * svd.matrixV().transpose();
  // Translation: (R n_a) . t = d_b - d_a in the least-squares sense.
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (const PlanePair& pair : pairs) {
    const Eigen::Vector3d mapped = b_from_a.rotation * pair.in_a.normal;
    ata += mapped * mapped.transpose();
    atb += mapped * (pair.in_b.distance - pair.in_a.distance);
  }
  b_from_a.translation = ata.ldlt().solve(atb);

  // Gauss-Newton on the weighted residuals, the sigmas re-estimated at each step.
  Sigmas sigmas = SigmasAt(pairs, b_from_a);
  Eigen::Matrix<double, 6, 6> h;
  Eigen::Matrix<double, 6, 1> g;
  for (int iteration = 0; iteration < 20; ++iteration) {
    NormalEquations(pairs, b_from_a, sigmas, &h, &g);
    const Eigen::Matrix<double, 6, 1> step = -h.ldlt().solve(g);
    b_from_a.rotation = ExpRotation(step.head<3>()) * b_from_a.rotation;
    b_from_a.translation += step.tail<3>();
    sigmas = SigmasAt(pairs, b_from_a);
    if (step.head<3>().norm() < 1e-12 && step.tail<3>().norm() < 1e-12) break;
  }
  NormalEquations(pairs, b_from_a, sigmas, &h, &g);
  PlaneRegistration registration;
  registration.b_from_a = b_from_a;
  registration.covariance = h.inverse();
  registration.normal_sigma = sigmas.normal;
  registration.distance_sigma = sigmas.distance;
  return registration;
}

}  // namespace lkcalib
