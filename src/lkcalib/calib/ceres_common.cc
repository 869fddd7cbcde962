#include "lkcalib/calib/ceres_common.h"

namespace lkcalib {

ceres::Solver::Options LevenbergMarquardtOptions(const SolverOptions& options) {
  ceres::Solver::Options ceres_options;
  ceres_options.minimizer_type = ceres::TRUST_REGION;
  ceres_options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  ceres_options.linear_solver_type = ceres::DENSE_QR;
  ceres_options.max_num_iterations = options.max_iterations;
  ceres_options.function_tolerance = options.function_tolerance;
  ceres_options.gradient_tolerance = options.gradient_tolerance;
  ceres_options.parameter_tolerance = options.parameter_tolerance;
  ceres_options.num_threads = 1;  // determinism: same result on any machine load
  ceres_options.logging_type = ceres::SILENT;
  ceres_options.minimizer_progress_to_stdout = false;
  return ceres_options;
}

ceres::LossFunction* MakeLossFunction(const RobustLoss& loss) {
  switch (loss.kind) {
    case RobustLoss::Kind::kHuber:
      return new ceres::HuberLoss(loss.scale);
    case RobustLoss::Kind::kCauchy:
      return new ceres::CauchyLoss(loss.scale);
    case RobustLoss::Kind::kNone:
      break;
  }
  return nullptr;
}

void FillFromSummary(const ceres::Solver::Summary& summary, SolverResult* result) {
  result->iterations = static_cast<int>(summary.iterations.size()) - 1;
  result->final_cost = summary.final_cost;
  result->converged = summary.termination_type == ceres::CONVERGENCE;
  result->message = summary.message;
}

}  // namespace lkcalib

#include <Eigen/LU>
#include <chrono>

#include "lkcalib/calib/cost_functions/beam.h"
#include "lkcalib/calib/cost_functions/orthogonal.h"
#include "lkcalib/calib/plane_covariance.h"

namespace lkcalib {
namespace {

// Fills result->covariance from the solved problem; leaves it empty when Ceres finds
// the Jacobian rank deficient.
void ComputeCovariance(ceres::Problem* problem, double* rotation_xyzw, double* translation,
                       int num_residuals, double final_cost, SolverResult* result) {
  ceres::Covariance::Options covariance_options;
  covariance_options.algorithm_type = ceres::DENSE_SVD;
  covariance_options.null_space_rank = 0;
  covariance_options.num_threads = 1;
  ceres::Covariance covariance(covariance_options);
  const std::vector<std::pair<const double*, const double*>> blocks = {
      {rotation_xyzw, rotation_xyzw}, {rotation_xyzw, translation}, {translation, translation}};
  if (!covariance.Compute(blocks, problem)) return;
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> rr, rt, tt;
  covariance.GetCovarianceBlockInTangentSpace(rotation_xyzw, rotation_xyzw, rr.data());
  covariance.GetCovarianceBlockInTangentSpace(rotation_xyzw, translation, rt.data());
  covariance.GetCovarianceBlockInTangentSpace(translation, translation, tt.data());
  // The manifold's tangent delta rotates by 2|delta| (Plus(x, delta) = [cos|delta|,
  // sin|delta| delta/|delta|] * x), so the rotation vector in the depth frame is 2 delta.
  const int dof = num_residuals - 6;
  const double residual_variance = dof > 0 ? 2.0 * final_cost / dof : 0.0;
  Eigen::Matrix<double, 6, 6> full;
  full.topLeftCorner<3, 3>() = 4.0 * rr;
  full.topRightCorner<3, 3>() = 2.0 * rt;
  full.bottomLeftCorner<3, 3>() = 2.0 * rt.transpose();
  full.bottomRightCorner<3, 3>() = tt;
  result->covariance = residual_variance * full;
}

}  // namespace

SolverResult SolveRotationTranslation(const std::string& method,
                                      const std::vector<PoseObservation>& observations,
                                      const RigidTransform& initial_depth_from_laser,
                                      const SolverOptions& options, PoseMetric metric,
                                      bool compute_covariance) {
  const auto start = std::chrono::steady_clock::now();
  Eigen::Quaterniond rotation(initial_depth_from_laser.rotation);
  rotation.normalize();
  Eigen::Vector3d translation = initial_depth_from_laser.translation;

  ceres::Problem problem;
  double constant = 0.0;  // what compressed orthogonal residuals leave out of the cost
  for (const PoseObservation& pose : observations) {
    if (options.loss.enabled()) {
      for (const Eigen::Vector2d& point : pose.points_in_laser) {
        const Eigen::Vector3d& n = pose.plane_in_camera.normal;
        const double d = pose.plane_in_camera.distance;
        ceres::CostFunction* cost = metric == PoseMetric::kOrthogonal
                                        ? OrthogonalResidual::Create(n, d, point)
                                        : BeamResidual::Create(n, d, point);
        problem.AddResidualBlock(cost, MakeLossFunction(options.loss), rotation.coeffs().data(),
                                 translation.data());
      }
      continue;
    }
    ceres::CostFunction* cost = nullptr;
    if (metric == PoseMetric::kOrthogonal) {
      const CompressedPose compressed = CompressPose(pose);
      constant += compressed.constant;
      cost = OrthogonalPoseResidual::Create(compressed);
    } else {
      cost = BeamPoseResidual::Create(pose.plane_in_camera.normal, pose.plane_in_camera.distance,
                                      pose.points_in_laser);
    }
    problem.AddResidualBlock(cost, nullptr, rotation.coeffs().data(), translation.data());
  }
  const int num_residuals = CountPoints(observations);
  problem.SetManifold(rotation.coeffs().data(), new ceres::EigenQuaternionManifold);

  ceres::Solver::Summary summary;
  ceres::Solve(LevenbergMarquardtOptions(options), &problem, &summary);

  SolverResult result;
  result.method = method;
  result.depth_from_laser.rotation = rotation.normalized().toRotationMatrix();
  result.depth_from_laser.translation = translation;
  FillFromSummary(summary, &result);
  result.final_cost += 0.5 * constant;
  result.loss = options.loss;
  if (compute_covariance && summary.IsSolutionUsable()) {
    // J^T J of the compressed problem is that of the one-residual-a-point problem.
    ComputeCovariance(&problem, rotation.coeffs().data(), translation.data(), num_residuals,
                      result.final_cost, &result);
    // The planes' own errors, when they carry them (a colour camera's; not depth planes).
    if (result.covariance && HasPlaneCovariance(observations)) {
      const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(
          LaserInformation(observations, result.depth_from_laser));
      if (lu.isInvertible())
        *result.covariance +=
            PlaneErrorCovariance(observations, result.depth_from_laser, lu.inverse(), 1.0);
    }
  }
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace lkcalib
