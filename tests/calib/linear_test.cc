#include "lkcalib/calib/solvers/linear.h"

#include <gtest/gtest.h>

#include "calib/test_scenes.h"
#include "lkcalib/common/error.h"

namespace lkcalib {
namespace {

TEST(LinearSolver, RecoversExactGeometry) {
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    const SyntheticScene scene = GenerateSyntheticCorrespondences(ExactOptions(seed));
    const SolverResult result = Ok(LinearSolver::Solve(scene.observations, {}, {}));
    EXPECT_LT(RotationError(result.depth_from_laser, scene.depth_from_laser), 1e-9) << seed;
    EXPECT_LT(TranslationError(result.depth_from_laser, scene.depth_from_laser), 1e-9) << seed;
    EXPECT_NEAR(result.depth_from_laser.rotation.determinant(), 1.0, 1e-12);
    EXPECT_TRUE(result.converged);
  }
}

TEST(LinearSolver, RecoversExactGeometryFromMinimalFivePoses) {
  SyntheticOptions options = ExactOptions(7);
  options.num_poses = LinearSolver::kMinPoses;
  options.points_per_pose = 2;  // two points a segment are all Eq. (5) uses
  const SyntheticScene scene = GenerateSyntheticCorrespondences(options);
  const SolverResult result = Ok(LinearSolver::Solve(scene.observations, {}, {}));
  EXPECT_LT(RotationError(result.depth_from_laser, scene.depth_from_laser), 1e-9);
  EXPECT_LT(TranslationError(result.depth_from_laser, scene.depth_from_laser), 1e-9);
}

TEST(LinearSolver, CompressedSystemHasTheSameNormalEquationsAsOneRowAPoint) {
  const SyntheticScene scene = GenerateSyntheticCorrespondences(NoisyOptions(3));
  const LinearSystem compressed = BuildLinearSystem(scene.observations);
  Eigen::Matrix<double, 9, 9> normal_matrix = Eigen::Matrix<double, 9, 9>::Zero();
  Eigen::Matrix<double, 9, 1> normal_rhs = Eigen::Matrix<double, 9, 1>::Zero();
  for (const PoseObservation& pose : scene.observations) {
    for (const Eigen::Vector2d& p : pose.points_in_laser) {
      // Row of Eq. (5): n^T (x) p~^T.
      Eigen::Matrix<double, 9, 1> row;
      const Eigen::Vector3d homogeneous(p.x(), p.y(), 1.0);
      for (int a = 0; a < 3; ++a)
        row.segment<3>(3 * a) = pose.plane_in_camera.normal(a) * homogeneous;
      normal_matrix += row * row.transpose();
      normal_rhs += row * pose.plane_in_camera.distance;
    }
  }
  EXPECT_TRUE((compressed.matrix.transpose() * compressed.matrix).isApprox(normal_matrix, 1e-10));
  EXPECT_TRUE((compressed.matrix.transpose() * compressed.rhs).isApprox(normal_rhs, 1e-10));
}

TEST(LinearSolver, RefusesFewerThanFivePoses) {
  SyntheticOptions options = ExactOptions();
  options.num_poses = 4;
  const SyntheticScene scene = GenerateSyntheticCorrespondences(options);
  const SolverOutcome outcome = LinearSolver::Solve(scene.observations, {}, {});
  ASSERT_FALSE(outcome.ok());
  EXPECT_NE(outcome.failure.find("at least 5"), std::string::npos) << outcome.failure;
}

TEST(LinearSolver, RefusesRankDeficientSystem) {
  // Five copies of the same pose: 2 independent equations, not 9.
  const SyntheticScene scene = GenerateSyntheticCorrespondences(ExactOptions());
  std::vector<PoseObservation> copies(5, scene.observations[0]);
  for (int j = 0; j < 5; ++j) copies[j].id = j;
  const SolverOutcome outcome = LinearSolver::Solve(copies, {}, {});
  ASSERT_FALSE(outcome.ok());
  EXPECT_NE(outcome.failure.find("rank"), std::string::npos) << outcome.failure;
}

TEST(LinearSolver, TransformFromHGuardsDeterminant) {
  // An H whose [h1 h2 h1 x h2] is close to a rotation stays a proper rotation.
  Eigen::Matrix3d h_matrix;
  h_matrix << 1.01, 0.02, 0.5,  //
      -0.01, 0.98, -0.2,        //
      0.03, 0.01, 0.1;
  const RigidTransform transform = LinearSolver::TransformFromH(h_matrix);
  EXPECT_NEAR(transform.rotation.determinant(), 1.0, 1e-12);
  EXPECT_TRUE(transform.translation.isApprox(Eigen::Vector3d(0.5, -0.2, 0.1)));
}

}  // namespace
}  // namespace lkcalib
