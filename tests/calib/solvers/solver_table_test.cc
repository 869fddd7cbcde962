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

SolverOptions WithDepthUnit() {
  SolverOptions options;
  options.depth_unit.baseline_focal = 0.075 * 575.8157;  // for rt-depth
  return options;
}

// One pose fewer than a solver's own minimum: the driver refuses that method by name,
// before its solver (or linear's start) runs.
TEST(SolverTable, EverySolverFailsOnItsOwnBelowItsMinimumPoses) {
  for (const SolverSpec& spec : SolverTable()) {
    if (!spec.available()) continue;
    ASSERT_GE(spec.min_poses, 3) << spec.name;  // no method determines R and t from fewer
    SyntheticOptions options = ExactOptions(12);
    options.num_poses = spec.min_poses - 1;
    const SyntheticScene scene = GenerateSyntheticCorrespondences(options);
    const MethodsOutcome outcome = RunMethods(scene.observations, {spec.name}, WithDepthUnit());
    EXPECT_FALSE(outcome.ok()) << spec.name;
    EXPECT_TRUE(outcome.results.empty()) << spec.name;
    EXPECT_EQ(outcome.failed_method, spec.name);
    const std::string expected = std::string(spec.name) + ": " +
                                 std::to_string(spec.min_poses - 1) + " poses given, at least " +
                                 std::to_string(spec.min_poses) + " needed";
    EXPECT_EQ(outcome.failure.rfind(expected, 0), 0u) << outcome.failure;
  }
}

// At a nonlinear method's own minimum but below linear's, the method that fails is the one
// asked for, saying that its start is missing and why.
TEST(SolverTable, ANonlinearMethodWithoutALinearStartFailsUnderItsOwnName) {
  const SyntheticScene scene = GenerateSyntheticCorrespondences([] {
    SyntheticOptions options = ExactOptions(12);
    options.num_poses = 3;
    return options;
  }());
  for (const SolverSpec& spec : SolverTable()) {
    if (!spec.available() || !spec.needs_initial || spec.min_poses > 3) continue;
    const MethodsOutcome outcome = RunMethods(scene.observations, {spec.name}, WithDepthUnit());
    EXPECT_EQ(outcome.failed_method, spec.name);
    EXPECT_EQ(outcome.failure.rfind(std::string(spec.name) + ": no linear start: linear", 0), 0u)
        << outcome.failure;
  }
}

// kStop ends at the first failure with no results; kContinue gives every method its own run,
// and one method's failure (rt-depth without the depth camera's b f) leaves the others'.
TEST(SolverTable, TheFailurePolicyStopsOrRunsEachMethodOnItsOwn) {
  const SyntheticScene scene = GenerateSyntheticCorrespondences(ExactOptions(12));
  const std::vector<std::string> methods = {"linear", "rt", "rt-depth", "beam"};
  const MethodsOutcome stopped = RunMethods(scene.observations, methods, SolverOptions());
  EXPECT_EQ(stopped.failed_method, "rt-depth");
  EXPECT_TRUE(stopped.results.empty());
  EXPECT_EQ(stopped.runs.size(), 3u);  // beam was not run

  const MethodsOutcome each =
      RunMethods(scene.observations, methods, SolverOptions(), OnFailure::kContinue);
  EXPECT_EQ(each.failed_method, "rt-depth");
  ASSERT_EQ(each.runs.size(), methods.size());
  ASSERT_EQ(each.results.size(), 3u);
  for (size_t k = 0; k < methods.size(); ++k) {
    EXPECT_EQ(each.runs[k].method, methods[k]);
    EXPECT_EQ(each.runs[k].result.has_value(), methods[k] != "rt-depth") << methods[k];
    EXPECT_EQ(each.runs[k].failure.empty(), methods[k] != "rt-depth") << each.runs[k].failure;
  }
  EXPECT_EQ(each.results[2].method, "beam");
  EXPECT_LT(TranslationError(each.results[2].depth_from_laser, scene.depth_from_laser), 1e-6);
}

}  // namespace
}  // namespace lkcalib
