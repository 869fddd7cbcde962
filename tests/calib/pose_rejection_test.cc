#include "lkcalib/calib/pose_rejection.h"

#include <gtest/gtest.h>

#include "calib/test_scenes.h"
#include "lkcalib/calib/registry.h"
#include "lkcalib/common/error.h"

namespace lkcalib {
namespace {

SyntheticScene SceneWithBadPoses(int num_poses, int num_bad, std::uint64_t seed) {
  SyntheticOptions options = NoisyOptions(seed);
  options.num_poses = num_poses;
  options.num_bad_poses = num_bad;
  options.bad_pose_offset = 0.08;
  options.bad_pose_rotation_deg = 6.0;
  return GenerateSyntheticCorrespondences(options);
}

TEST(RejectInconsistentPoses, FindsExactlyTheTwoBadPosesOfTwelve) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const SyntheticScene scene = SceneWithBadPoses(12, 2, seed);
    const PoseRejectionResult result =
        RejectInconsistentPoses(scene.observations, RobustEstimationOptions(), SolverOptions());
    EXPECT_EQ(result.rejected_ids, (std::vector<int>{10, 11})) << seed;
    EXPECT_TRUE(result.subsets_exhaustive);
    EXPECT_EQ(result.subsets_tried, 792);
    EXPECT_TRUE(result.threshold_automatic);
    EXPECT_GT(result.threshold, 0.0);
  }
}

TEST(RejectInconsistentPoses, KeepsEveryPoseOfACleanScene) {
  const SyntheticScene scene = SceneWithBadPoses(12, 0, 4);
  const PoseRejectionResult result =
      RejectInconsistentPoses(scene.observations, RobustEstimationOptions(), SolverOptions());
  EXPECT_TRUE(result.rejected_ids.empty());
  EXPECT_EQ(result.inlier_ids.size(), 12u);
}

TEST(RejectInconsistentPoses, GivenThresholdUsesMsacAndReportsIt) {
  const SyntheticScene scene = SceneWithBadPoses(16, 3, 5);
  RobustEstimationOptions options;
  options.threshold = 0.03;
  options.max_subsets = 500;  // C(16, 5) = 4368: sampled, seeded
  const PoseRejectionResult result =
      RejectInconsistentPoses(scene.observations, options, SolverOptions());
  EXPECT_EQ(result.rejected_ids, (std::vector<int>{13, 14, 15}));
  EXPECT_FALSE(result.threshold_automatic);
  EXPECT_FALSE(result.subsets_exhaustive);
  EXPECT_DOUBLE_EQ(result.threshold, 0.03);
  // Same seed, same draws.
  const PoseRejectionResult again =
      RejectInconsistentPoses(scene.observations, options, SolverOptions());
  EXPECT_EQ(again.rejected_ids, result.rejected_ids);
  EXPECT_EQ(again.pose_rms.front(), result.pose_rms.front());
}

TEST(RejectInconsistentPoses, AfterRejectionTheCalibrationIsAccurate) {
  const SyntheticScene scene = SceneWithBadPoses(12, 2, 6);
  const PoseRejectionResult result =
      RejectInconsistentPoses(scene.observations, RobustEstimationOptions(), SolverOptions());
  ASSERT_EQ(result.inlier_ids, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  const std::vector<PoseObservation> inliers = SelectPoses(scene.observations, result.inlier_ids);
  ASSERT_EQ(inliers.size(), 10u);
  const SolverResult rt = Ok(RunMethods(inliers, {"rt"}, SolverOptions()))[0];
  const SolverResult contaminated = Ok(RunMethods(scene.observations, {"rt"}, SolverOptions()))[0];
  EXPECT_LT(TranslationError(rt.depth_from_laser, scene.depth_from_laser),
            TranslationError(contaminated.depth_from_laser, scene.depth_from_laser));
  EXPECT_EQ(result.inlier_ids.size(), 10u);
}

TEST(RejectInconsistentPoses, RefusesTooFewPoses) {
  const SyntheticScene scene = SceneWithBadPoses(5, 0, 7);
  EXPECT_THROW(
      RejectInconsistentPoses(scene.observations, RobustEstimationOptions(), SolverOptions()),
      InputError);
}

TEST(RejectInconsistentPoses, RefusesANonPositiveThreshold) {
  const SyntheticScene scene = SceneWithBadPoses(8, 0, 8);
  RobustEstimationOptions options;
  options.threshold = -1.0;
  EXPECT_THROW(RejectInconsistentPoses(scene.observations, options, SolverOptions()), InputError);
}

}  // namespace
}  // namespace lkcalib
