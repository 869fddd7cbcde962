// Walks the solver table (calib/registry.cc): every solver built here solves a
// well-posed noisy synthetic scene to the truth within what its noise allows, through
// the same call the CLI and the experiments use. A solver added to the table is tested
// here without a line of this file changing.
#include <gtest/gtest.h>

#include "calib/test_scenes.h"
#include "lkcalib/calib/registry.h"

namespace lkcalib {
namespace {

TEST(SolverTable, EverySolverRecoversANoisyWellPosedSceneWithinItsNoise) {
  SyntheticOptions options;
  options.seed = 11;
  options.num_poses = 24;
  options.range_noise = 0.005;     // 5 mm along each beam
  options.normal_noise_deg = 0.2;  // a RANSAC plane of a Kinect target at 1-3 m
  options.distance_noise = 0.002;
  const SyntheticScene scene = GenerateSyntheticCorrespondences(options);
  SolverOptions solver_options;
  solver_options.depth_unit.baseline_focal = 0.075 * 575.8157;  // for rt-depth
  int solved = 0;
  for (const SolverSpec& spec : SolverTable()) {
    if (!spec.available()) continue;
    const MethodsOutcome outcome = RunMethods(scene.observations, {spec.name}, solver_options);
    ASSERT_TRUE(outcome.ok()) << spec.name << ": " << outcome.failure;
    ASSERT_EQ(outcome.results.size(), 1u);
    const SolverResult& result = outcome.results[0];
    EXPECT_EQ(result.method, spec.name);
    EXPECT_TRUE(result.depth_from_laser.rotation.allFinite()) << spec.name;
    EXPECT_LT(RotationError(result.depth_from_laser, scene.depth_from_laser) * 180 / M_PI, 1.0)
        << spec.name;
    EXPECT_LT(TranslationError(result.depth_from_laser, scene.depth_from_laser), 0.02) << spec.name;
    ++solved;
  }
  EXPECT_GE(solved, 5);
}

TEST(SolverTable, EverySolverFailsAsAValueOnTooFewPoses) {
  SyntheticOptions options = ExactOptions(12);
  options.num_poses = 3;
  const SyntheticScene scene = GenerateSyntheticCorrespondences(options);
  for (const SolverSpec& spec : SolverTable()) {
    if (!spec.available()) continue;
    SolverOptions solver_options;
    solver_options.depth_unit.baseline_focal = 0.075 * 575.8157;
    const MethodsOutcome outcome = RunMethods(scene.observations, {spec.name}, solver_options);
    EXPECT_FALSE(outcome.ok()) << spec.name;
    EXPECT_TRUE(outcome.results.empty()) << spec.name;
    EXPECT_NE(outcome.failure.find("at least 5"), std::string::npos) << outcome.failure;
  }
}

}  // namespace
}  // namespace lkcalib
