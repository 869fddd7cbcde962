#include "lkcalib/calib/depth_unit_registration.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <boost/math/distributions/fisher_f.hpp>
#include <cmath>

#include "lkcalib/calib/plane_registration.h"
#include "lkcalib/common/error.h"
#include "lkcalib/common/format.h"

namespace lkcalib {

Plane UnitCorrection::Apply(const Plane& measured) const {
  // a = n / d of the plane n . P = d (a normal of any length: a perturbed one in the
  // covariance's derivatives).
  if (!(std::abs(measured.distance) > 0.0)) return measured;
  const Eigen::Vector3d a = measured.normal / measured.distance;
  const double lateral = focal_scale * disparity_scale;
  const Eigen::Vector3d q(lateral * a.x(), lateral * a.y(),
                          disparity_scale * a.z() + inverse_depth_offset);
  const double size = q.norm();
  if (!(size > 0.0)) return measured;
  return Plane{q / size, 1.0 / size}.Canonical();
}

bool ParseUnitModel(const std::string& name, UnitModel* model) {
  if (name == "none")
    *model = UnitModel::kNone;
  else if (name == "rt-depth")
    *model = UnitModel::kRtDepth;
  else if (name == "free")
    *model = UnitModel::kFree;
  else
    return false;
  return true;
}

const char* UnitModelName(UnitModel model) {
  switch (model) {
    case UnitModel::kNone:
      return "none";
    case UnitModel::kRtDepth:
      return "rt-depth";
    case UnitModel::kFree:
      return "free";
  }
  return "none";
}

namespace {

using Matrix9d = Eigen::Matrix<double, 9, 9>;
using Vector9d = Eigen::Matrix<double, 9, 1>;

int UnitParameters(UnitModel model) {
  return model == UnitModel::kNone ? 0 : model == UnitModel::kRtDepth ? 2 : 3;
}

struct State {
  RigidTransform camera_from_depth;
  UnitCorrection correction;
};

// The state moved by `step`: (w, t) then the model's unit parameters (s, beta) or
// (s, alpha, beta).
State Moved(const State& state, const Eigen::VectorXd& step, UnitModel model) {
  State moved = state;
  moved.camera_from_depth.rotation = ExpRotation(step.head<3>()) * state.camera_from_depth.rotation;
  moved.camera_from_depth.translation += step.segment<3>(3);
  UnitCorrection& c = moved.correction;
  if (model == UnitModel::kRtDepth) {
    c.focal_scale += step(6);
    c.disparity_scale = 1.0 / c.focal_scale;
    c.inverse_depth_offset += step(7);
  } else if (model == UnitModel::kFree) {
    c.focal_scale += step(6);
    c.disparity_scale += step(7);
    c.inverse_depth_offset += step(8);
  }
  return moved;
}

// e1, e2: orthonormal to n.
void TangentBasis(const Eigen::Vector3d& n, Eigen::Vector3d* e1, Eigen::Vector3d* e2) {
  const Eigen::Vector3d seed =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  *e1 = (seed - seed.dot(n) * n).normalized();
  *e2 = n.cross(*e1);
}

struct Pair {
  UnitPlanePair planes;
  Eigen::Vector3d e1, e2;  // of the colour normal
};

Eigen::Vector3d Residual(const Pair& pair, const Plane& depth, const State& state) {
  const Plane p = state.correction.Apply(depth);
  const Eigen::Vector3d n = state.camera_from_depth.rotation * p.normal;
  return {pair.e1.dot(n), pair.e2.dot(n),
          p.distance + n.dot(state.camera_from_depth.translation) - pair.planes.color.distance};
}

// d r / d state, 3 x p, by central differences.
Eigen::MatrixXd StateJacobian(const Pair& pair, const State& state, UnitModel model, int p) {
  Eigen::MatrixXd jacobian(3, p);
  for (int k = 0; k < p; ++k) {
    const double h = 1e-6;
    Eigen::VectorXd step = Eigen::VectorXd::Zero(p);
    step(k) = h;
    const Eigen::Vector3d plus = Residual(pair, pair.planes.depth, Moved(state, step, model));
    step(k) = -h;
    const Eigen::Vector3d minus = Residual(pair, pair.planes.depth, Moved(state, step, model));
    jacobian.col(k) = (plus - minus) / (2 * h);
  }
  return jacobian;
}

// The covariance of r from the two planes' (nx, ny, nz, d) covariances.
Eigen::Matrix3d ResidualCovariance(const Pair& pair, const State& state) {
  Eigen::Matrix<double, 3, 4> depth_jacobian;
  for (int k = 0; k < 4; ++k) {
    const double h = 1e-7;
    Plane plus = pair.planes.depth, minus = pair.planes.depth;
    if (k < 3) {
      plus.normal(k) += h;
      minus.normal(k) -= h;
    } else {
      plus.distance += h;
      minus.distance -= h;
    }
    depth_jacobian.col(k) = (Residual(pair, plus, state) - Residual(pair, minus, state)) / (2 * h);
  }
  // A tilt of the colour normal by theta_k about e_k's partner moves e_k . R n by -theta_k.
  Eigen::Matrix<double, 3, 4> color_jacobian = Eigen::Matrix<double, 3, 4>::Zero();
  color_jacobian.block<1, 3>(0, 0) = -pair.e1.transpose();
  color_jacobian.block<1, 3>(1, 0) = -pair.e2.transpose();
  color_jacobian(2, 3) = -1.0;
  Eigen::Matrix3d covariance =
      depth_jacobian * *pair.planes.depth_covariance * depth_jacobian.transpose() +
      color_jacobian * *pair.planes.color_covariance * color_jacobian.transpose();
  covariance.diagonal().array() += 1e-16;  // a plane stated exact is still a number
  return covariance;
}

struct Fit {
  State state;
  std::vector<Eigen::Matrix3d> weights;  // per pair, without the variance factor
  double chi2 = 0.0;
  int iterations = 0;
  Eigen::MatrixXd information;  // J^T W J
  double normal_sigma = 0.0, distance_sigma = 0.0;
};

double Cost(const std::vector<Pair>& pairs, const std::vector<Eigen::Matrix3d>& weights,
            const State& state) {
  double cost = 0.0;
  for (size_t k = 0; k < pairs.size(); ++k) {
    const Eigen::Vector3d r = Residual(pairs[k], pairs[k].planes.depth, state);
    cost += r.dot(weights[k] * r);
  }
  return cost;
}

// Levenberg-Marquardt from `start` with fixed weights.
void Minimise(const std::vector<Pair>& pairs, UnitModel model, int p, Fit* fit) {
  double lambda = 1e-3;
  double cost = Cost(pairs, fit->weights, fit->state);
  for (int iteration = 0; iteration < 100; ++iteration) {
    Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(p, p);
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(p);
    for (size_t k = 0; k < pairs.size(); ++k) {
      const Eigen::MatrixXd j = StateJacobian(pairs[k], fit->state, model, p);
      const Eigen::Vector3d r = Residual(pairs[k], pairs[k].planes.depth, fit->state);
      normal += j.transpose() * fit->weights[k] * j;
      gradient += j.transpose() * fit->weights[k] * r;
    }
    fit->information = normal;
    bool moved = false;
    for (int attempt = 0; attempt < 20 && !moved; ++attempt) {
      Eigen::MatrixXd damped = normal;
      damped.diagonal() += lambda * normal.diagonal();
      const Eigen::VectorXd step = -damped.ldlt().solve(gradient);
      if (!step.allFinite()) break;
      const State next = Moved(fit->state, step, model);
      const double next_cost = Cost(pairs, fit->weights, next);
      if (next_cost <= cost) {
        const bool small = step.norm() < 1e-12 || cost - next_cost < 1e-14 * (1.0 + cost);
        fit->state = next;
        cost = next_cost;
        lambda = std::max(lambda / 10.0, 1e-12);
        moved = true;
        fit->iterations = iteration + 1;
        if (small) {
          fit->chi2 = cost;
          return;
        }
      } else {
        lambda *= 10.0;
      }
    }
    if (!moved) break;
  }
  fit->chi2 = cost;
}

// `downweight`: each pose's weight times this (1 for a least-squares fit).
Fit Solve(const std::vector<Pair>& pairs, bool weighted, UnitModel model, int p, const State& start,
          const std::vector<double>& downweight) {
  Fit fit;
  fit.state = start;
  const int m = static_cast<int>(pairs.size());
  if (weighted) {
    // The weights at the start, then once more at the estimate (they hardly move).
    for (int round = 0; round < 2; ++round) {
      fit.weights.clear();
      for (size_t k = 0; k < pairs.size(); ++k)
        fit.weights.push_back(downweight[k] * ResidualCovariance(pairs[k], fit.state).inverse());
      Minimise(pairs, model, p, &fit);
    }
    return fit;
  }
  // Every pose alike, (s_n, s_n, s_d) from the residuals, re-estimated three times.
  double sn2 = 1e-6, sd2 = 1e-6;
  auto assign = [&] {
    fit.weights.clear();
    for (double scale : downweight)
      fit.weights.push_back(scale * Eigen::Vector3d(1 / sn2, 1 / sn2, 1 / sd2).asDiagonal());
  };
  for (int round = 0; round < 4; ++round) {
    assign();
    Minimise(pairs, model, p, &fit);
    double normal = 0.0, distance = 0.0;
    for (size_t k = 0; k < pairs.size(); ++k) {
      const Eigen::Vector3d r = Residual(pairs[k], pairs[k].planes.depth, fit.state);
      normal += downweight[k] * r.head<2>().squaredNorm();
      distance += downweight[k] * r(2) * r(2);
    }
    sn2 = std::max(normal / std::max(2 * m - 3, 1), 1e-16);
    sd2 = std::max(distance / std::max(m - 3 - (p - 6), 1), 1e-16);
  }
  assign();
  fit.chi2 = Cost(pairs, fit.weights, fit.state);
  fit.normal_sigma = std::sqrt(sn2);
  fit.distance_sigma = std::sqrt(sd2);
  return fit;
}

UnitPairCheck CheckOf(const Pair& pair, const Fit& fit, size_t k, double variance_factor) {
  const Eigen::Vector3d r = Residual(pair, pair.planes.depth, fit.state);
  UnitPairCheck check;
  check.id = pair.planes.id;
  const Plane p = fit.state.correction.Apply(pair.planes.depth);
  const Eigen::Vector3d n = fit.state.camera_from_depth.rotation * p.normal;
  check.angle = std::acos(std::clamp(n.dot(pair.planes.color.normal), -1.0, 1.0));
  check.distance = r(2);
  check.z = std::sqrt(std::max(r.dot(fit.weights[k] * r), 0.0) / variance_factor);
  return check;
}

}  // namespace

UnitRegistration RegisterDepthUnit(std::vector<UnitPlanePair> planes,
                                   const UnitRegistrationOptions& options,
                                   const std::string& source) {
  const UnitModel model = options.model;
  const int p = 6 + UnitParameters(model);
  const bool weighted =
      !planes.empty() && std::all_of(planes.begin(), planes.end(), [](const UnitPlanePair& pair) {
        return pair.depth_covariance && pair.color_covariance;
      });
  UnitRegistration result;
  result.model = model;
  result.weighted = weighted;
  const size_t most_rejected = planes.size() / 4;
  for (;;) {
    std::vector<PlanePair> plain;
    std::vector<Pair> pairs;
    for (const UnitPlanePair& pair : planes) {
      plain.push_back({pair.id, pair.depth, pair.color});
      Pair p_pair{pair, {}, {}};
      p_pair.planes.depth = pair.depth.Canonical();
      p_pair.planes.color = pair.color.Canonical();
      TangentBasis(p_pair.planes.color.normal, &p_pair.e1, &p_pair.e2);
      pairs.push_back(p_pair);
    }
    std::string failure;
    const std::optional<PlaneRegistration> start =
        RegisterPlanes(plain, options.min_normal_spread_deg, &failure);
    if (!start) throw InputError(source + ": " + failure);
    const int m = static_cast<int>(pairs.size());
    if (3 * m - p < 3) {
      throw InputError(source + ": " + std::to_string(m) + " poses in both cameras: expected at " +
                       "least " + std::to_string((p + 5) / 3) + " to estimate camera_from_depth " +
                       "and the unit (" + UnitModelName(model) + ")");
    }
    State initial;
    initial.camera_from_depth = start->b_from_a;
    const int dof = 3 * m - p;
    // Which pose is seen wrong: a least-squares fit spreads one bad pose over the others, so
    // the poses are judged at a robust fit first (Cauchy weights 1 / (1 + (z / 2.5 sigma)^2),
    // sigma the poses' robust scale, iterated), then fitted by least squares without it.
    std::vector<double> downweight(pairs.size(), 1.0);
    Fit robust = Solve(pairs, weighted, model, p, initial, downweight);
    std::vector<double> zs(pairs.size());
    double scale = 1.0;
    for (int round = 0; round < 6; ++round) {
      for (size_t k = 0; k < pairs.size(); ++k) {
        const Eigen::Vector3d r = Residual(pairs[k], pairs[k].planes.depth, robust.state);
        zs[k] = std::sqrt(std::max(r.dot(robust.weights[k] * r) / downweight[k], 0.0));
      }
      std::vector<double> sorted = zs;
      std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
      // The median of a chi with 3 degrees of freedom is 1.538.
      scale = std::max(sorted[sorted.size() / 2] / 1.538, 1e-12);
      for (size_t k = 0; k < pairs.size(); ++k) {
        const double u = zs[k] / (2.5 * scale);
        downweight[k] = 1.0 / (1.0 + u * u);
      }
      robust = Solve(pairs, weighted, model, p, robust.state, downweight);
    }
    size_t worst = 0;
    for (size_t k = 1; k < zs.size(); ++k)
      if (zs[k] > zs[worst]) worst = k;
    // The worst pose against a least-squares fit of the others: its residual over its
    // covariance and their variance factor is a chi with 3 degrees of freedom when it is as
    // good as they are.
    if (m > 6 && result.rejected.size() < most_rejected) {
      std::vector<Pair> others = pairs;
      others.erase(others.begin() + static_cast<long>(worst));
      const Fit without =
          Solve(others, weighted, model, p, robust.state, std::vector<double>(m - 1, 1.0));
      const double others_factor =
          weighted ? std::max(without.chi2 / std::max(3 * (m - 1) - p, 1), 1e-300) : 1.0;
      // Its residual's covariance: its planes' and the others' estimate's, carried to it.
      const Eigen::Matrix3d own =
          weighted
              ? Eigen::Matrix3d(others_factor * ResidualCovariance(pairs[worst], without.state))
              : Eigen::Matrix3d(without.weights.front().inverse());
      const Eigen::MatrixXd j = StateJacobian(pairs[worst], without.state, model, p);
      const Eigen::MatrixXd estimate =
          others_factor * without.information.ldlt().solve(Eigen::MatrixXd::Identity(p, p));
      const Eigen::Matrix3d predicted = own + j * estimate * j.transpose();
      Fit judged = without;
      judged.weights.assign(1, predicted.inverse());
      UnitPairCheck out = CheckOf(pairs[worst], judged, 0, 1.0);
      // z^2 / 3 is F(3, the others' degrees of freedom) when the pose is as good as they
      // are; the worst of m poses against the level over m (Bonferroni).
      const int others_dof = std::max(3 * (m - 1) - p, 1);
      const boost::math::fisher_f distribution(3.0, others_dof);
      out.p = boost::math::cdf(boost::math::complement(distribution, out.z * out.z / 3.0));
      if (out.p < options.pose_significance / m) {
        result.rejected.push_back(out);
        planes.erase(planes.begin() + static_cast<long>(worst));
        continue;
      }
    }
    const Fit fit = Solve(pairs, weighted, model, p, initial, std::vector<double>(m, 1.0));
    const double factor = weighted ? std::max(fit.chi2 / dof, 1e-300) : 1.0;
    std::vector<UnitPairCheck> checks;
    for (size_t k = 0; k < pairs.size(); ++k) checks.push_back(CheckOf(pairs[k], fit, k, factor));
    // The covariance, in (w, t, s, alpha, beta).
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(fit.information);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0.0)) {
      throw InputError(source + ": the planes do not determine camera_from_depth and the unit (" +
                       UnitModelName(model) + "): boards at more distances and tilts are needed");
    }
    const Eigen::MatrixXd inverse = factor * ldlt.solve(Eigen::MatrixXd::Identity(p, p));
    Eigen::MatrixXd to_full = Eigen::MatrixXd::Zero(9, p);
    to_full.topLeftCorner(6, 6).setIdentity();
    const double s = fit.state.correction.focal_scale;
    if (model == UnitModel::kRtDepth) {
      to_full(6, 6) = 1.0;
      to_full(7, 6) = -1.0 / (s * s);
      to_full(8, 7) = 1.0;
    } else if (model == UnitModel::kFree) {
      to_full.bottomRightCorner(3, 3).setIdentity();
    }
    result.covariance = to_full * inverse * to_full.transpose();
    const char* names[3] = {"focal scale s", "disparity scale alpha", "inverse depth offset beta"};
    for (int k = 0; k < 3 && model != UnitModel::kNone; ++k) {
      const double sigma = std::sqrt(std::max(result.covariance(6 + k, 6 + k), 0.0));
      if (!std::isfinite(sigma) || sigma > options.max_unit_sigma) {
        throw InputError(source + ": the planes do not determine the unit's " + names[k] +
                         " (1-sigma " + Fixed(sigma, 3) + ", more than " +
                         Fixed(options.max_unit_sigma, 3) +
                         "): boards at more distances and tilts are needed, or --unit none");
      }
    }
    result.camera_from_depth = fit.state.camera_from_depth;
    result.correction = fit.state.correction;
    result.variance_factor = factor;
    result.normal_sigma = fit.normal_sigma;
    result.distance_sigma = fit.distance_sigma;
    result.dof = dof;
    result.iterations = fit.iterations;
    result.poses = std::move(checks);
    return result;
  }
}

}  // namespace lkcalib
