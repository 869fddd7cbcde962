#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "calib/test_scenes.h"
#include "lkcalib/calib/registry.h"
#include "lkcalib/calib/solvers/linear.h"
#include "lkcalib/calib/solvers/rotation_translation.h"
#include "lkcalib/calib/solvers/translation_only.h"
#include "lkcalib/common/random.h"
#include "lkcalib/eval/metrics.h"
#ifdef LKCALIB_HAVE_IPOPT
#include "lkcalib/calib/solvers/rotation_translation_ipopt.h"
#endif

namespace lkcalib {
namespace {

// A start away from the truth, so that the nonlinear solvers have work to do.
RigidTransform Perturbed(const RigidTransform& truth) {
  RigidTransform start = truth;
  start.rotation = Eigen::AngleAxisd(0.05, Eigen::Vector3d(1, 2, -1).normalized()) * truth.rotation;
  start.translation += Eigen::Vector3d(0.03, -0.02, 0.04);
  return start;
}

TEST(NonlinearSolvers, RecoverExactGeometryFromAPerturbedStart) {
  const SyntheticScene scene = GenerateSyntheticCorrespondences(ExactOptions(5));
  const RigidTransform start = Perturbed(scene.depth_from_laser);
  const SolverOptions options;
  std::vector<SolverResult> results = {
      Ok(RotationTranslationSolverSpec().solve(scene.observations, start, options)),
      Ok(BeamSolverSpec().solve(scene.observations, start, options))};
#ifdef LKCALIB_HAVE_IPOPT
  results.push_back(
      Ok(RotationTranslationIpoptSolverSpec().solve(scene.observations, start, options)));
#endif
  for (const SolverResult& result : results) {
    EXPECT_TRUE(result.converged) << result.method << ": " << result.message;
    EXPECT_LT(RotationError(result.depth_from_laser, scene.depth_from_laser), 1e-9)
        << result.method;
    EXPECT_LT(TranslationError(result.depth_from_laser, scene.depth_from_laser), 1e-9)
        << result.method;
  }
}

TEST(TranslationOnlySolver, RecoversTranslationWithTheTrueRotation) {
  const SyntheticScene scene = GenerateSyntheticCorrespondences(ExactOptions(6));
  RigidTransform start = scene.depth_from_laser;
  start.translation += Eigen::Vector3d(0.1, 0.1, -0.1);
  const SolverResult result =
      Ok(TranslationOnlySolverSpec().solve(scene.observations, start, SolverOptions()));
  EXPECT_TRUE(result.converged) << result.message;
  EXPECT_LT(TranslationError(result.depth_from_laser, scene.depth_from_laser), 1e-9);
  EXPECT_EQ(result.depth_from_laser.rotation, start.rotation);
}

TEST(RegistryRunMethods, AllMethodsRecoverExactGeometry) {
  const SyntheticScene scene = GenerateSyntheticCorrespondences(ExactOptions(8));
  SolverOptions options;
  options.depth_unit.baseline_focal = 0.075 * 575.8157;  // rt-depth: exact planes, no unit error
  const std::vector<SolverResult> results =
      Ok(RunMethods(scene.observations, AvailableMethodNames(), options));
  ASSERT_EQ(results.size(), AvailableMethodNames().size());
  for (const SolverResult& result : results) {
    EXPECT_LT(RotationError(result.depth_from_laser, scene.depth_from_laser), 1e-9)
        << result.method;
    EXPECT_LT(TranslationError(result.depth_from_laser, scene.depth_from_laser), 1e-9)
        << result.method;
  }
}

TEST(NonlinearSolvers, BeatLinearWithNoise) {
  // Error against the ground truth, summed over several noisy scenes.
  double linear_error = 0.0, t_error = 0.0, rt_error = 0.0, beam_error = 0.0;
  for (std::uint64_t seed = 10; seed < 20; ++seed) {
    const SyntheticScene scene = GenerateSyntheticCorrespondences(NoisyOptions(seed));
    const std::vector<SolverResult> results =
        Ok(RunMethods(scene.observations, {"linear", "t", "rt", "beam"}, SolverOptions()));
    linear_error += TranslationError(results[0].depth_from_laser, scene.depth_from_laser);
    t_error += TranslationError(results[1].depth_from_laser, scene.depth_from_laser);
    rt_error += TranslationError(results[2].depth_from_laser, scene.depth_from_laser);
    beam_error += TranslationError(results[3].depth_from_laser, scene.depth_from_laser);
    // In its own metric each refinement is at least as good as the linear start.
    const double linear_rms =
        ComputeOverallRms(scene.observations, results[0].depth_from_laser).orthogonal;
    EXPECT_LE(ComputeOverallRms(scene.observations, results[1].depth_from_laser).orthogonal,
              linear_rms);
    EXPECT_LE(ComputeOverallRms(scene.observations, results[2].depth_from_laser).orthogonal,
              ComputeOverallRms(scene.observations, results[1].depth_from_laser).orthogonal);
    EXPECT_LE(ComputeOverallRms(scene.observations, results[3].depth_from_laser).beam,
              ComputeOverallRms(scene.observations, results[2].depth_from_laser).beam + 1e-12);
  }
  EXPECT_LT(t_error, linear_error);
  EXPECT_LT(rt_error, linear_error);
  EXPECT_LT(beam_error, linear_error);
}

#ifdef LKCALIB_HAVE_IPOPT
TEST(RotationTranslationIpoptSolver, AgreesWithCeresOnNoisyData) {
  for (std::uint64_t seed : {21, 22, 23}) {
    const SyntheticScene scene = GenerateSyntheticCorrespondences(NoisyOptions(seed));
    const SolverResult linear = Ok(LinearSolver::Solve(scene.observations, {}, {}));
    const SolverOptions options;
    const SolverResult ceres_rt = Ok(RotationTranslationSolverSpec().solve(
        scene.observations, linear.depth_from_laser, options));
    const SolverResult ipopt_rt = Ok(RotationTranslationIpoptSolverSpec().solve(
        scene.observations, linear.depth_from_laser, options));
    EXPECT_TRUE(ipopt_rt.converged) << ipopt_rt.message;
    EXPECT_LT(RotationError(ceres_rt.depth_from_laser, ipopt_rt.depth_from_laser), 1e-6) << seed;
    EXPECT_LT(TranslationError(ceres_rt.depth_from_laser, ipopt_rt.depth_from_laser), 1e-6) << seed;
    EXPECT_NEAR(ceres_rt.final_cost, ipopt_rt.final_cost, 1e-9 * ceres_rt.final_cost);
  }
}

TEST(RotationTranslationIpoptSolver, LimitedMemoryHessianGetsCloseAndSaysHowFar) {
  const SyntheticScene scene = GenerateSyntheticCorrespondences(NoisyOptions(22));
  const SolverResult linear = Ok(LinearSolver::Solve(scene.observations, {}, {}));
  SolverOptions options;
  options.rt_ipopt.exact_hessian = false;
  const SolverResult ceres_rt = Ok(
      RotationTranslationSolverSpec().solve(scene.observations, linear.depth_from_laser, options));
  const SolverResult ipopt_rt = Ok(RotationTranslationIpoptSolverSpec().solve(
      scene.observations, linear.depth_from_laser, options));
  EXPECT_FALSE(ipopt_rt.message.empty());
  EXPECT_LT(RotationError(ceres_rt.depth_from_laser, ipopt_rt.depth_from_laser), 1e-4);
  EXPECT_LT(TranslationError(ceres_rt.depth_from_laser, ipopt_rt.depth_from_laser), 1e-4);
  EXPECT_NEAR(ceres_rt.final_cost, ipopt_rt.final_cost, 1e-6 * ceres_rt.final_cost);
}
#endif

TEST(RotationTranslationSolver, CovarianceShrinksWithMorePoints) {
  SyntheticOptions few = NoisyOptions(30);
  few.points_per_pose = 20;
  SyntheticOptions many = NoisyOptions(30);
  many.points_per_pose = 320;
  const SyntheticScene few_scene = GenerateSyntheticCorrespondences(few);
  const SyntheticScene many_scene = GenerateSyntheticCorrespondences(many);
  const SolverResult few_result =
      Ok(RunMethods(few_scene.observations, {"rt"}, SolverOptions()))[0];
  const SolverResult many_result =
      Ok(RunMethods(many_scene.observations, {"rt"}, SolverOptions()))[0];
  ASSERT_TRUE(few_result.covariance.has_value());
  ASSERT_TRUE(many_result.covariance.has_value());
  const Eigen::Matrix<double, 6, 6>& c = *few_result.covariance;
  EXPECT_TRUE(c.isApprox(c.transpose(), 1e-9));
  EXPECT_GT(c.eigenvalues().real().minCoeff(), 0.0);
  EXPECT_LT(many_result.covariance->trace(), few_result.covariance->trace());
}

TEST(RotationTranslationSolver, CovarianceMatchesTheSpreadOverNoiseDraws) {
  // The reported translation std against the spread of the estimates over seeds; range
  // noise only, so the residual model behind the covariance holds.
  std::vector<Eigen::Vector3d> translations;
  Eigen::Vector3d predicted_variance = Eigen::Vector3d::Zero();
  const int draws = 40;
  SyntheticOptions base;  // exact: the only noise is the 1 cm drawn below
  base.rig_perturbation_deg = 0.0;
  base.rig_perturbation_m = 0.0;
  const std::vector<PoseObservation> exact = GenerateSyntheticCorrespondences(base).observations;
  for (int k = 0; k < draws; ++k) {
    // Same planes, new laser noise: perturb the exact points along their rays.
    Random random(100 + k);
    std::vector<PoseObservation> noisy = exact;
    for (PoseObservation& pose : noisy) {
      for (Eigen::Vector2d& p : pose.points_in_laser) p *= 1.0 + random.Gaussian(0.01) / p.norm();
    }
    const SolverResult result = Ok(RunMethods(noisy, {"rt"}, SolverOptions()))[0];
    translations.push_back(result.depth_from_laser.translation);
    predicted_variance += result.covariance->diagonal().tail<3>() / draws;
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& t : translations) mean += t / draws;
  Eigen::Vector3d variance = Eigen::Vector3d::Zero();
  for (const auto& t : translations) variance += (t - mean).cwiseAbs2() / (draws - 1);
  for (int axis = 0; axis < 3; ++axis) {
    const double ratio = std::sqrt(variance(axis) / predicted_variance(axis));
    EXPECT_GT(ratio, 0.6) << axis;
    EXPECT_LT(ratio, 1.6) << axis;
  }
}

}  // namespace
}  // namespace lkcalib

namespace lkcalib {
namespace {

// A robust loss keeps gross outliers (a beam that hit something behind the target, a
// mixed pixel) from pulling the solution; plain least squares, the paper's, does not.
TEST(RobustLoss, CauchyResistsGrossOutliersWherePlainLeastSquaresDoesNot) {
  int better = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    SyntheticOptions options = NoisyOptions(seed);
    options.normal_noise_deg = 0.2;
    options.distance_noise = 0.002;
    options.range_noise = 0.005;
    SyntheticScene scene = GenerateSyntheticCorrespondences(options);
    for (PoseObservation& pose : scene.observations) {
      for (size_t i = 0; i < pose.points_in_laser.size(); i += 8) {
        pose.points_in_laser[i] *= 1.0 + 0.3 / pose.points_in_laser[i].norm();  // 30 cm long
      }
    }
    SolverOptions plain;
    SolverOptions robust;
    std::string error;
    robust.loss = *RobustLoss::Parse("cauchy:0.02", &error);
    for (const char* method : {"t", "rt", "beam"}) {
      const SolverResult a = Ok(RunMethods(scene.observations, {method}, plain))[0];
      const SolverResult b = Ok(RunMethods(scene.observations, {method}, robust))[0];
      EXPECT_EQ(b.loss.ToString(), "cauchy:0.02");
      better += TranslationError(b.depth_from_laser, scene.depth_from_laser) <
                TranslationError(a.depth_from_laser, scene.depth_from_laser);
    }
  }
  EXPECT_GE(better, 13) << "of 15";
}

TEST(RobustLoss, ParsesItsThreeFormsAndRefusesTheRest) {
  std::string error;
  EXPECT_EQ(RobustLoss::Parse("none", &error)->kind, RobustLoss::Kind::kNone);
  EXPECT_EQ(RobustLoss::Parse("huber:0.01", &error)->ToString(), "huber:0.01");
  EXPECT_DOUBLE_EQ(RobustLoss::Parse("cauchy:0.05", &error)->scale, 0.05);
  for (const char* bad : {"cauchy", "cauchy:", "cauchy:-1", "cauchy:x", "tukey:1", "huber:nan"}) {
    EXPECT_FALSE(RobustLoss::Parse(bad, &error).has_value()) << bad;
  }
}

}  // namespace
}  // namespace lkcalib
