#include "lkcalib/calib/solvers/translation_only.h"

#include <chrono>

#include "lkcalib/calib/ceres_common.h"
#include "lkcalib/calib/cost_functions/orthogonal.h"
#include "lkcalib/calib/pose_compression.h"

namespace lkcalib {
namespace {

SolverOutcome Solve(const std::vector<PoseObservation>& observations,
                    const RigidTransform& initial_depth_from_laser, const SolverOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Eigen::Vector3d translation = initial_depth_from_laser.translation;
  ceres::Problem problem;
  double constant = 0.0;  // what the compressed residuals leave out of the cost
  for (const PoseObservation& pose : observations) {
    if (options.loss.enabled()) {
      for (const Eigen::Vector2d& point : pose.points_in_laser) {
        problem.AddResidualBlock(OrthogonalTranslationResidual::Create(
                                     pose.plane_in_camera.normal, pose.plane_in_camera.distance,
                                     point, initial_depth_from_laser.rotation),
                                 MakeLossFunction(options.loss), translation.data());
      }
      continue;
    }
    const CompressedPose compressed = CompressPose(pose);
    constant += compressed.constant;
    problem.AddResidualBlock(
        OrthogonalPoseTranslationResidual::Create(compressed, initial_depth_from_laser.rotation),
        nullptr, translation.data());
  }
  ceres::Solver::Summary summary;
  ceres::Solve(LevenbergMarquardtOptions(options), &problem, &summary);

  SolverResult result;
  result.method = "t";
  result.depth_from_laser.rotation = initial_depth_from_laser.rotation;
  result.depth_from_laser.translation = translation;
  FillFromSummary(summary, &result);
  result.final_cost += 0.5 * constant;
  result.loss = options.loss;
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return SolverOutcome::Success(std::move(result));
}

}  // namespace

SolverSpec TranslationOnlySolverSpec() {
  return {"t",
          "t opt.",
          3,
          "each plane fixes the translation along its normal only",
          /*needs_initial=*/true,
          /*needs_depth_camera=*/false,
          &Solve};
}

}  // namespace lkcalib
