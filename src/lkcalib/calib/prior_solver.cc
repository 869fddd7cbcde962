#include "lkcalib/calib/prior_solver.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "lkcalib/calib/plane_covariance.h"

namespace lkcalib {

namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

struct Normal {
  Matrix6 data = Matrix6::Zero();  // J^T J of the laser residuals (unweighted)
  Vector6 data_gradient = Vector6::Zero();
  double data_sum = 0.0;  // sum r^2
  int points = 0;
};

// The laser residuals' normal equations at (R, t): dr/dw = (R p) x n, dr/dt = n.
Normal DataNormal(const std::vector<PoseObservation>& observations, const RigidTransform& x) {
  Normal normal;
  for (const PoseObservation& pose : observations) {
    for (const Eigen::Vector2d& p : pose.points_in_laser) {
      const LaserResidual residual = LaserResidualAt(pose, p, x);
      normal.data += residual.j * residual.j.transpose();
      normal.data_gradient += residual.j * residual.r;
      normal.data_sum += residual.r * residual.r;
      ++normal.points;
    }
  }
  return normal;
}

// The prior's residuals W (log(R R0^T), t - t0); their Jacobian is W to first order.
Vector6 PriorResidual(const RigidTransform& x, const TransformPrior& prior, const Vector6& weight) {
  Vector6 r;
  r << LogRotation(x.rotation * prior.parent_from_child.rotation.transpose()),
      x.translation - prior.parent_from_child.translation;
  return weight.cwiseProduct(r);
}

double Cost(const Normal& normal, const Vector6& prior_residual, double s2) {
  return normal.data_sum / s2 + prior_residual.squaredNorm();
}

// Levenberg-Marquardt from `x` at a fixed s^2; returns the iterations taken.
int Minimise(const std::vector<PoseObservation>& observations, const TransformPrior& prior,
             const Vector6& weight, double s2, int max_iterations, RigidTransform* x) {
  double lambda = 1e-4;
  Normal normal = DataNormal(observations, *x);
  Vector6 prior_r = PriorResidual(*x, prior, weight);
  double cost = Cost(normal, prior_r, s2);
  int iteration = 0;
  for (; iteration < max_iterations; ++iteration) {
    Matrix6 h = normal.data / s2;
    h.diagonal() += weight.cwiseProduct(weight);
    const Vector6 g = normal.data_gradient / s2 + weight.cwiseProduct(prior_r);
    Matrix6 damped = h;
    damped.diagonal() *= 1.0 + lambda;
    const Vector6 step = -damped.ldlt().solve(g);
    RigidTransform next;
    next.rotation = ExpRotation(step.head<3>()) * x->rotation;
    next.translation = x->translation + step.tail<3>();
    const Normal next_normal = DataNormal(observations, next);
    const Vector6 next_prior_r = PriorResidual(next, prior, weight);
    const double next_cost = Cost(next_normal, next_prior_r, s2);
    if (next_cost <= cost) {
      const bool done = cost - next_cost <= 1e-14 * (1.0 + cost) || step.norm() < 1e-13;
      *x = next, normal = next_normal, prior_r = next_prior_r, cost = next_cost;
      lambda = std::max(lambda / 10.0, 1e-12);
      if (done) break;
    } else {
      lambda *= 10.0;
      if (lambda > 1e10) break;
    }
  }
  return iteration;
}

}  // namespace

PriorSolution SolveWithPrior(const std::vector<PoseObservation>& observations,
                             const TransformPrior& prior, const SolverOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Vector6 sigma;
  sigma << prior.sigma_rotation, prior.sigma_translation;
  const Vector6 weight = sigma.cwiseInverse();
  RigidTransform x = prior.parent_from_child;
  double s2 = 0.01 * 0.01;  // 1 cm to start; then from the residuals
  int iterations = 0;
  double p = 0.0;
  Normal normal;
  for (int round = 0; round < 10; ++round) {
    iterations += Minimise(observations, prior, weight, s2, options.max_iterations, &x);
    normal = DataNormal(observations, x);
    Matrix6 h = normal.data / s2;
    h.diagonal() += weight.cwiseProduct(weight);
    p = (normal.data / s2 * h.inverse()).trace();
    const double dof = normal.points - p;
    const double next = dof > 0.5 ? normal.data_sum / dof : s2;
    const bool settled = std::abs(next - s2) <= 1e-6 * s2;
    s2 = std::max(next, 1e-12);
    if (settled) break;
  }
  Matrix6 h = normal.data / s2;
  h.diagonal() += weight.cwiseProduct(weight);
  const Matrix6 h_inverse = h.inverse();
  // The planes' own errors, when they carry them (calib/plane_covariance.h).
  Matrix6 posterior = h_inverse;
  if (HasPlaneCovariance(observations))
    posterior += PlaneErrorCovariance(observations, x, h_inverse, 1.0 / s2);

  PriorSolution solution;
  solution.point_sigma = std::sqrt(s2);
  solution.data_parameters = p;
  solution.source = prior.source;
  SolverResult& result = solution.result;
  result.method = "rt";
  result.depth_from_laser = x;
  result.iterations = iterations;
  result.final_cost = 0.5 * normal.data_sum;
  result.converged = true;
  result.message = "MAP with the prior " + prior.source;
  result.covariance = posterior;
  static const char* kNames[] = {"rx", "ry", "rz", "tx", "ty", "tz"};
  const Eigen::Vector3d deviation =
      LogRotation(x.rotation * prior.parent_from_child.rotation.transpose());
  for (int i = 0; i < 6; ++i) {
    PriorComponent& c = solution.components[static_cast<size_t>(i)];
    c.name = kNames[i];
    c.estimate = i < 3 ? deviation[i] : x.translation[i - 3];
    c.nominal = i < 3 ? 0.0 : prior.parent_from_child.translation[i - 3];
    c.prior_sigma = sigma[i];
    c.posterior_sigma = std::sqrt(std::max(0.0, posterior(i, i)));
    c.data_share = 1.0 - posterior(i, i) / (sigma[i] * sigma[i]);
    c.source = c.data_share > 0.9 ? "data" : c.data_share < 0.1 ? "prior" : "data and prior";
  }
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return solution;
}

std::string FormatPriorComponents(const PriorSolution& solution) {
  std::ostringstream out;
  out << std::fixed;
  for (const PriorComponent& c : solution.components) {
    const bool rotation = c.name[0] == 'r';
    const double scale = rotation ? 180.0 / M_PI : 1000.0;
    const char* unit = rotation ? " deg" : " mm";
    out << "  " << c.name << (rotation ? " (about the nominal) " : "                     ")
        << std::setprecision(rotation ? 3 : 1) << std::showpos << c.estimate * scale
        << std::noshowpos << " +- " << c.posterior_sigma * scale << unit << "   prior 1-sigma "
        << c.prior_sigma * scale << unit << "   from the " << c.source << " ("
        << std::setprecision(0) << 100.0 * std::max(0.0, c.data_share)
        << " % of its information)\n";
  }
  for (const PriorComponent& c : solution.components) {
    const double sigmas = std::abs(c.estimate - c.nominal) / c.prior_sigma;
    if (sigmas > 3.0)
      out << "  WARNING: " << c.name << " ended " << std::setprecision(1) << sigmas
          << " prior sigmas from the nominal: the prior, or the data in a weakly observed "
             "direction (systematic errors fitted), is wrong; check it on the overlays\n";
  }
  out << std::setprecision(2) << "  laser residual sigma " << 1000.0 * solution.point_sigma
      << " mm; the data determine " << solution.data_parameters << " of the 6 parameters\n";
  return out.str();
}

}  // namespace lkcalib
