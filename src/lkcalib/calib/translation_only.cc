#include "lkcalib/calib/translation_only.h"

#include <chrono>

#include "lkcalib/calib/ceres_common.h"
#include "lkcalib/calib/cost_functions/orthogonal.h"

namespace lkcalib {

SolverResult TranslationOnlySolver::Solve(const std::vector<PoseObservation>& observations,
                                          const RigidTransform& initial_depth_from_laser,
                                          const SolverOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Eigen::Vector3d translation = initial_depth_from_laser.translation;
  ceres::Problem problem;
  for (const PoseObservation& pose : observations) {
    for (const Eigen::Vector2d& point : pose.points_in_laser) {
      problem.AddResidualBlock(
          OrthogonalTranslationResidual::Create(pose.plane_in_depth.normal,
                                                pose.plane_in_depth.distance,
                                                initial_depth_from_laser.rotation *
                                                    LiftLaserPoint(point)),
          nullptr, translation.data());
    }
  }
  ceres::Solver::Summary summary;
  ceres::Solve(LevenbergMarquardtOptions(options), &problem, &summary);

  SolverResult result;
  result.method = "t";
  result.depth_from_laser.rotation = initial_depth_from_laser.rotation;
  result.depth_from_laser.translation = translation;
  FillFromSummary(summary, &result);
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace lkcalib
