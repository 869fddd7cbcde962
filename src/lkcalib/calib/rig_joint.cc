#include "lkcalib/calib/rig_joint.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <map>

#include "lkcalib/calib/cramer_rao_bound.h"
#include "lkcalib/calib/plane_covariance.h"

namespace lkcalib {
namespace {

struct SharedPose {
  const PoseObservation* depth;
  const PoseObservation* color;
};

struct Problem {
  std::vector<SharedPose> shared;
  std::vector<const PoseObservation*> depth_only;
  std::vector<const PoseObservation*> color_only;
  double s_a = 0.0, s_b = 0.0;
  Eigen::Vector4d pair_variance = Eigen::Vector4d::Zero();  // n (x3), d
  int Size() const { return 12 + 3 * static_cast<int>(shared.size()); }
};

struct State {
  RigidTransform dl, cd;
  std::vector<Plane> planes;  // the shared poses' boards, depth frame
};

// The tangent basis of n (calib/cramer_rao_bound.h's) as the two columns of a matrix.
Eigen::Matrix<double, 3, 2> TangentColumns(const Eigen::Vector3d& n) {
  Eigen::Vector3d b1, b2;
  TangentBasis(n, &b1, &b2);
  Eigen::Matrix<double, 3, 2> basis;
  basis << b1, b2;
  return basis;
}

// A measured plane's covariance as its residual (n_j - n, d_j - d) sees it, kept invertible:
// along n the normal's residual is second order, so a floor of 1 % of the mean normal
// variance.
Eigen::Matrix4d PlaneCovariance(const PoseObservation& pose, const Problem& problem) {
  if (!pose.plane_covariance) return problem.pair_variance.asDiagonal();
  Eigen::Matrix4d covariance = *pose.plane_covariance;
  const double floor = 0.01 * covariance.topLeftCorner<3, 3>().trace() / 2.0 + 1e-30;
  covariance.diagonal().head<3>().array() += floor;
  covariance(3, 3) += 0.01 * covariance(3, 3) + 1e-30;
  return covariance;
}

class Accumulator {
 public:
  explicit Accumulator(int size)
      : h_(Eigen::MatrixXd::Zero(size, size)), g_(Eigen::VectorXd::Zero(size)) {}
  // Rows `j` (columns of the whole problem) and residuals `r` with covariance `covariance`.
  void Add(const Eigen::MatrixXd& j, const Eigen::VectorXd& r, const Eigen::MatrixXd& covariance) {
    const Eigen::LLT<Eigen::MatrixXd> llt(covariance);
    const Eigen::MatrixXd wj = llt.matrixL().solve(j);
    const Eigen::VectorXd wr = llt.matrixL().solve(r);
    h_.noalias() += wj.transpose() * wj;
    g_.noalias() += wj.transpose() * wr;
    cost_ += 0.5 * wr.squaredNorm();
  }
  // One row with standard deviation `sigma`.
  void AddRow(const Eigen::VectorXd& row, double r, double sigma) {
    h_.noalias() += row * row.transpose() / (sigma * sigma);
    g_.noalias() += row * r / (sigma * sigma);
    cost_ += 0.5 * r * r / (sigma * sigma);
  }
  Eigen::MatrixXd h_;
  Eigen::VectorXd g_;
  double cost_ = 0.0;
};

Accumulator Evaluate(const Problem& problem, const State& state) {
  const int size = problem.Size();
  Accumulator sum(size);
  const Eigen::Matrix3d& r_dl = state.dl.rotation;
  const Eigen::Matrix3d& r_cd = state.cd.rotation;
  const Eigen::Vector3d& t_cd = state.cd.translation;
  // A pose one camera saw: its laser rows whitened with its plane's error.
  auto single = [&](const PoseObservation& pose, const RigidTransform& x,
                    const Eigen::Matrix<double, 6, 12>& to_links, double sigma) {
    const int n = static_cast<int>(pose.points_in_laser.size());
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(n, size);
    Eigen::VectorXd r(n);
    Eigen::MatrixXd b(n, 4);
    for (int k = 0; k < n; ++k) {
      const LaserResidual residual = LaserResidualAt(pose, pose.points_in_laser[k], x);
      j.row(k).head<12>() = residual.j.transpose() * to_links;
      r(k) = residual.r;
      b.row(k) = residual.b;
    }
    Eigen::MatrixXd covariance = Eigen::MatrixXd::Identity(n, n) * sigma * sigma;
    if (pose.plane_covariance) covariance += b * *pose.plane_covariance * b.transpose();
    sum.Add(j, r, covariance);
  };
  Eigen::Matrix<double, 6, 12> depth_links = Eigen::Matrix<double, 6, 12>::Zero();
  depth_links.leftCols<6>().setIdentity();
  for (const PoseObservation* pose : problem.depth_only)
    single(*pose, state.dl, depth_links, problem.s_a);
  const RigidTransform cl = state.cd * state.dl;
  const Eigen::Matrix<double, 6, 12> m = CompositionJacobian(state.dl, state.cd);
  for (const PoseObservation* pose : problem.color_only) single(*pose, cl, m, problem.s_b);
  for (size_t s = 0; s < problem.shared.size(); ++s) {
    const SharedPose& pose = problem.shared[s];
    const Plane& plane = state.planes[s];
    const Eigen::Vector3d& n = plane.normal;
    const Eigen::Matrix<double, 3, 2> e = TangentColumns(n);
    const int column = 12 + 3 * static_cast<int>(s);
    // The laser points on the plane.
    for (const Eigen::Vector2d& p : pose.depth->points_in_laser) {
      const Eigen::Vector3d rotated = r_dl * LiftLaserPoint(p);
      const Eigen::Vector3d q = rotated + state.dl.translation;
      Eigen::VectorXd row = Eigen::VectorXd::Zero(size);
      row.segment<3>(0) = rotated.cross(n);
      row.segment<3>(3) = n;
      row(column) = e.col(0).dot(n.cross(q));
      row(column + 1) = e.col(1).dot(n.cross(q));
      row(column + 2) = -1.0;
      sum.AddRow(row, n.dot(q) - plane.distance, problem.s_a);
    }
    // The depth plane measures it.
    const Plane& measured = pose.depth->plane_in_camera;
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(4, size);
    Eigen::VectorXd r(4);
    r << n - measured.normal, plane.distance - measured.distance;
    j.block<3, 1>(0, column) = e.col(0).cross(n);
    j.block<3, 1>(0, column + 1) = e.col(1).cross(n);
    j(3, column + 2) = 1.0;
    sum.Add(j, r, PlaneCovariance(*pose.depth, problem));
    // The colour plane measures it through camera_from_depth.
    const Plane& seen = pose.color->plane_in_camera;
    const Eigen::Vector3d mapped = r_cd * n;
    j.setZero();
    r << mapped - seen.normal, plane.distance + mapped.dot(t_cd) - seen.distance;
    j.block<3, 3>(0, 6) = -Skew(mapped);
    j.block<1, 3>(3, 6) = mapped.cross(t_cd).transpose();
    j.block<1, 3>(3, 9) = mapped.transpose();
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3d dn = r_cd * e.col(k).cross(n);
      j.block<3, 1>(0, column + k) = dn;
      j(3, column + k) = dn.dot(t_cd);
    }
    j(3, column + 2) = 1.0;
    sum.Add(j, r, PlaneCovariance(*pose.color, problem));
  }
  return sum;
}

State Step(const State& state, const Eigen::VectorXd& step) {
  State next = state;
  next.dl.rotation = ExpRotation(step.segment<3>(0)) * state.dl.rotation;
  next.dl.translation += step.segment<3>(3);
  next.cd.rotation = ExpRotation(step.segment<3>(6)) * state.cd.rotation;
  next.cd.translation += step.segment<3>(9);
  for (size_t s = 0; s < state.planes.size(); ++s) {
    const Eigen::Vector3d& n = state.planes[s].normal;
    const Eigen::Matrix<double, 3, 2> e = TangentColumns(n);
    const Eigen::Vector3d u = e * step.segment<2>(12 + 3 * s);
    next.planes[s].normal = (ExpRotation(u) * n).normalized();
    next.planes[s].distance += step(12 + 3 * s + 2);
  }
  return next;
}

}  // namespace

Eigen::Matrix<double, 6, 12> CompositionJacobian(const RigidTransform& depth_from_laser,
                                                 const RigidTransform& camera_from_depth) {
  const Eigen::Matrix3d& r = camera_from_depth.rotation;
  Eigen::Matrix<double, 6, 12> m = Eigen::Matrix<double, 6, 12>::Zero();
  m.block<3, 3>(0, 0) = r;
  m.block<3, 3>(3, 3) = r;
  m.block<3, 3>(0, 6) = Eigen::Matrix3d::Identity();
  m.block<3, 3>(3, 6) = -Skew(r * depth_from_laser.translation);
  m.block<3, 3>(3, 9) = Eigen::Matrix3d::Identity();
  return m;
}

JointRigEstimate EstimateJointRig(const JointRigInput& input,
                                  const RigidTransform& initial_depth_from_laser,
                                  const RigidTransform& initial_camera_from_depth) {
  Problem problem;
  problem.s_a = input.laser_depth_sigma;
  problem.s_b = input.laser_camera_sigma;
  State state{initial_depth_from_laser, initial_camera_from_depth, {}};
  std::map<int, const PoseObservation*> color_by_id;
  for (const PoseObservation& pose : *input.color) color_by_id[pose.id] = &pose;
  std::map<int, bool> in_depth;
  for (const PoseObservation& pose : *input.depth) {
    in_depth[pose.id] = true;
    const auto found = color_by_id.find(pose.id);
    if (found == color_by_id.end()) {
      problem.depth_only.push_back(&pose);
    } else {
      problem.shared.push_back({&pose, found->second});
      state.planes.push_back(pose.plane_in_camera);
    }
  }
  for (const PoseObservation& pose : *input.color) {
    if (!in_depth.count(pose.id)) problem.color_only.push_back(&pose);
  }
  problem.pair_variance = input.pair_variance;
  JointRigEstimate estimate;
  Accumulator current = Evaluate(problem, state);
  double lambda = 1e-6;
  for (int iteration = 0; iteration < 100; ++iteration) {
    Eigen::MatrixXd damped = current.h_;
    damped.diagonal() *= 1.0 + lambda;
    const Eigen::VectorXd step = -damped.ldlt().solve(current.g_);
    const State next = Step(state, step);
    Accumulator evaluated = Evaluate(problem, next);
    estimate.iterations = iteration + 1;
    if (evaluated.cost_ <= current.cost_) {
      const bool settled =
          current.cost_ - evaluated.cost_ <= 1e-15 * current.cost_ || step.norm() < 1e-13;
      state = next;
      current = std::move(evaluated);
      lambda = std::max(lambda / 10.0, 1e-12);
      if (settled) break;
    } else {
      lambda *= 10.0;
      if (lambda > 1e8) break;
    }
  }
  estimate.depth_from_laser = state.dl;
  estimate.camera_from_depth = state.cd;
  estimate.covariance = current.h_.inverse().topLeftCorner<12, 12>();
  return estimate;
}

}  // namespace lkcalib
