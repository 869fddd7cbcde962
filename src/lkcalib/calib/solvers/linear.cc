#include "lkcalib/calib/solvers/linear.h"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <chrono>
#include <sstream>

#include "lkcalib/calib/pose_compression.h"

namespace lkcalib {
namespace {

// Relative singular value below which the system of Eq. (5) is taken as rank deficient.
constexpr double kRankTolerance = 1e-9;

}  // namespace

LinearSystem BuildLinearSystem(const std::vector<PoseObservation>& observations) {
  LinearSystem system;
  system.matrix.setZero(3 * static_cast<Eigen::Index>(observations.size()), 9);
  system.rhs.setZero(3 * static_cast<Eigen::Index>(observations.size()));
  for (size_t j = 0; j < observations.size(); ++j) {
    const CompressedPose pose = CompressPose(observations[j]);
    const Eigen::Index row = 3 * static_cast<Eigen::Index>(j);
    // The pose's rows of Eq. (5), (n^T (x) P) h = d 1_n, compressed (pose_compression.h).
    for (Eigen::Index a = 0; a < 3; ++a) {
      system.matrix.block<3, 3>(row, 3 * a) = pose.normal[a] * pose.r_factor;
    }
    system.rhs.segment<3>(row) = pose.distance * pose.projected_ones;
  }
  return system;
}

RigidTransform LinearSolver::TransformFromH(const Eigen::Matrix3d& h_matrix) {
  const Eigen::Vector3d h1 = h_matrix.col(0);
  const Eigen::Vector3d h2 = h_matrix.col(1);
  Eigen::Matrix3d rotation_estimate;
  rotation_estimate << h1, h2, h1.cross(h2);  // Eq. (6), generally not a rotation
  RigidTransform depth_from_laser;
  depth_from_laser.rotation = ProjectToRotation(rotation_estimate);
  depth_from_laser.translation = h_matrix.col(2);  // Eq. (7) under Eq. (2), see header
  return depth_from_laser;
}

SolverSpec LinearSolver::Spec() {
  return {"linear",
          "Linear",
          kMinPoses,
          kMinPosesWhy,
          /*needs_initial=*/false,
          /*needs_depth_camera=*/false,
          &Solve};
}

SolverOutcome LinearSolver::Solve(const std::vector<PoseObservation>& observations,
                                  const RigidTransform& /*initial_depth_from_laser*/,
                                  const SolverOptions& /*options*/) {
  const auto start = std::chrono::steady_clock::now();
  if (static_cast<int>(observations.size()) < kMinPoses) {
    std::ostringstream message;
    message << "linear solver: " << observations.size() << " poses given, at least " << kMinPoses
            << " needed (" << kMinPosesWhy << ")";
    return SolverOutcome::Failure(message.str());
  }
  const LinearSystem system = BuildLinearSystem(observations);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(system.matrix,
                                              Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& singular_values = svd.singularValues();
  const double smallest_relative = singular_values(8) / singular_values(0);
  if (!(smallest_relative > kRankTolerance)) {
    int rank = 0;
    for (int k = 0; k < 9; ++k) rank += singular_values(k) > kRankTolerance * singular_values(0);
    std::ostringstream message;
    message << "linear solver: the system of Eq. (5) has rank " << rank
            << " < 9 (smallest relative singular value " << smallest_relative
            << "): the poses' planes and laser segments do not determine H; add poses at other "
               "orientations";
    return SolverOutcome::Failure(message.str());
  }
  const Eigen::Matrix<double, 9, 1> h = svd.solve(system.rhs);
  const Eigen::Matrix3d h_matrix =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(h.data());

  SolverResult result;
  result.method = "linear";
  result.depth_from_laser = TransformFromH(h_matrix);
  result.iterations = 1;
  double sum_squares = 0.0;  // Eq. (5)'s own residuals, one a laser point
  for (const PoseObservation& pose : observations) {
    for (const Eigen::Vector2d& point : pose.points_in_laser) {
      const Eigen::Vector3d homogeneous(point.x(), point.y(), 1.0);  // p~ of Eq. (4)
      const double residual =
          pose.plane_in_camera.normal.dot(h_matrix * homogeneous) - pose.plane_in_camera.distance;
      sum_squares += residual * residual;
    }
  }
  result.final_cost = 0.5 * sum_squares;
  result.converged = true;
  result.message = "closed form (SVD least squares of Eq. 5, SO(3) projection)";
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return SolverOutcome::Success(std::move(result));
}

}  // namespace lkcalib
