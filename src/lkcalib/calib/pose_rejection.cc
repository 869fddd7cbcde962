#include "lkcalib/calib/pose_rejection.h"

#include <cmath>
#include <sstream>

#include "lkcalib/calib/solvers/rotation_translation.h"
#include "lkcalib/common/error.h"
#include "lkcalib/geometry/laser_plane_distance.h"

namespace lkcalib {

PoseModelEstimator::PoseModelEstimator(const SolverOptions& options)
    : subset_options_(options), refine_options_(options) {
  subset_options_.rt.compute_covariance = false;
  subset_options_.max_iterations = std::min(subset_options_.max_iterations, 50);
  subset_options_.function_tolerance = 1e-10;
  subset_options_.gradient_tolerance = 1e-12;
  subset_options_.parameter_tolerance = 1e-10;
  refine_options_.rt.compute_covariance = false;
}

std::vector<RigidTransform> PoseModelEstimator::Estimate(const std::vector<Sample>& poses) const {
  const SolverOutcome linear = LinearSolver::Solve(poses, {}, subset_options_);
  if (!linear.ok()) return {};
  const SolverOutcome rt = RotationTranslationSolverSpec().solve(
      poses, linear.result->depth_from_laser, subset_options_);
  if (!rt.ok()) return {};
  return {rt.result->depth_from_laser};
}

RigidTransform PoseModelEstimator::Refine(const std::vector<Sample>& poses,
                                          const Model& start) const {
  const SolverOutcome rt = RotationTranslationSolverSpec().solve(poses, start, refine_options_);
  return rt.ok() ? rt.result->depth_from_laser : start;
}

std::vector<double> PoseModelEstimator::Residuals(const std::vector<Sample>& poses,
                                                  const Model& model) const {
  std::vector<double> rms;
  rms.reserve(poses.size());
  for (const PoseObservation& pose : poses) {
    double sum = 0.0;
    for (const Eigen::Vector2d& point : pose.points_in_laser) {
      const double e =
          OrthogonalDistance<double>(model.rotation, model.translation, pose.plane_in_camera.normal,
                                     pose.plane_in_camera.distance, point);
      sum += e * e;
    }
    rms.push_back(pose.points_in_laser.empty()
                      ? 0.0
                      : std::sqrt(sum / static_cast<double>(pose.points_in_laser.size())));
  }
  return rms;
}

PoseRejectionResult RejectInconsistentPoses(const std::vector<PoseObservation>& observations,
                                            const RobustEstimationOptions& options,
                                            const SolverOptions& solver_options) {
  std::string error;
  if (!options.Check(&error)) throw InputError("pose rejection: " + error);
  const int m = static_cast<int>(observations.size());
  const int k = PoseModelEstimator::kMinNumSamples;
  if (m <= k) {
    std::ostringstream message;
    message << "pose rejection: " << m << " poses, need more than " << k
            << " to find inconsistent ones";
    throw InputError(message.str());
  }
  const PoseModelEstimator estimator(solver_options);
  const RobustEstimationReport<RigidTransform> report =
      EstimateRobustly(observations, estimator, options);
  if (!report.success) throw InputError("pose rejection: " + report.failure);

  PoseRejectionResult result;
  result.threshold_automatic = !options.threshold.has_value();
  result.subsets_tried = report.subsets_tried;
  result.subsets_exhaustive = report.subsets_exhaustive;
  result.threshold = report.threshold;
  result.pose_rms = estimator.Residuals(observations, report.model);
  for (int j = 0; j < m; ++j) {
    const bool inlier = std::binary_search(report.inliers.begin(), report.inliers.end(), j);
    (inlier ? result.inlier_ids : result.rejected_ids).push_back(observations[j].id);
  }
  return result;
}

}  // namespace lkcalib
