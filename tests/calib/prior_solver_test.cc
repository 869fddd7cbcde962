// rt with a prior (calib/prior_solver.h) on a degenerate capture built exactly: every board
// normal horizontal (the ACFR case), so the vertical translation and the scan plane's two
// tilts are unobservable; and on a well-spread scene, where a wide prior changes nothing.
#include "lkcalib/calib/prior_solver.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "calib/test_scenes.h"

namespace lkcalib {
namespace {

RigidTransform CameraFromLaser() {
  RigidTransform t;
  // Laser x forward -> camera z, laser y left -> camera -x, laser z up -> camera -y, then
  // turned a little.
  Eigen::Matrix3d nominal;
  nominal << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  t.rotation = Eigen::AngleAxisd(0.02, Eigen::Vector3d(0.3, 0.5, 0.8).normalized()) * nominal;
  t.translation = Eigen::Vector3d(0.04, 0.08, -0.03);
  return t;
}

// Boards whose normals are horizontal in the camera (y = 0), seen by the laser at
// `truth`, with Gaussian range noise along the line of sight.
std::vector<PoseObservation> HorizontalNormals(const RigidTransform& truth, double noise) {
  std::mt19937_64 generator(3);
  std::normal_distribution<double> gauss(0.0, noise);
  std::vector<PoseObservation> poses;
  const double yaws[] = {-0.6, -0.3, 0.0, 0.25, 0.5, 0.7};
  const double distances[] = {0.9, 1.3, 1.1, 1.6, 0.8, 1.2};
  for (int j = 0; j < 6; ++j) {
    PoseObservation pose;
    pose.id = j;
    pose.plane_in_camera.normal = Eigen::Vector3d(std::sin(yaws[j]), 0.0, std::cos(yaws[j]));
    pose.plane_in_camera.distance = distances[j];
    // The scan line: a . p = b in the laser's plane.
    const Eigen::Vector3d n_laser = truth.rotation.transpose() * pose.plane_in_camera.normal;
    const Eigen::Vector2d a = n_laser.head<2>();
    const double b =
        pose.plane_in_camera.distance - pose.plane_in_camera.normal.dot(truth.translation);
    const Eigen::Vector2d foot = a * b / a.squaredNorm();
    const Eigen::Vector2d along(-a.y(), a.x());
    for (int k = -15; k <= 15; ++k) {
      const Eigen::Vector2d p = foot + along.normalized() * (0.015 * k);
      pose.points_in_laser.push_back(p * (1.0 + gauss(generator) / p.norm()));
    }
    poses.push_back(pose);
  }
  return poses;
}

TEST(PriorSolver, DataGiveTheObservableComponentsAndThePriorTheRest) {
  const RigidTransform truth = CameraFromLaser();
  const std::vector<PoseObservation> poses = HorizontalNormals(truth, 0.003);
  TransformPrior prior;
  Eigen::Matrix3d nominal;
  nominal << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  prior.parent_from_child.rotation = nominal;                          // 1.1 deg from the truth
  prior.parent_from_child.translation = Eigen::Vector3d(0, 0.075, 0);  // y measured to 5 mm
  prior.sigma_translation = Eigen::Vector3d(1.0, 0.01, 1.0);
  prior.sigma_rotation = Eigen::Vector3d(1.5, 90.0, 1.5) * M_PI / 180.0;
  prior.source = "test prior";
  const PriorSolution solution = SolveWithPrior(poses, prior, SolverOptions());
  const auto& c = solution.components;
  // x, z and the yaw (about the camera's y) from the data, near the truth.
  EXPECT_EQ(c[1].source, "data");
  EXPECT_EQ(c[3].source, "data");
  EXPECT_EQ(c[5].source, "data");
  EXPECT_NEAR(c[3].estimate, truth.translation.x(), 4 * c[3].posterior_sigma);
  EXPECT_NEAR(c[5].estimate, truth.translation.z(), 4 * c[5].posterior_sigma);
  EXPECT_LT(c[3].posterior_sigma, 0.005);
  // The height and the two tilts from the prior: their posterior is the prior's.
  for (int i : {0, 2, 4}) {
    EXPECT_EQ(c[static_cast<size_t>(i)].source, "prior") << c[static_cast<size_t>(i)].name;
    EXPECT_NEAR(c[static_cast<size_t>(i)].posterior_sigma / c[static_cast<size_t>(i)].prior_sigma,
                1.0, 0.05);
  }
  EXPECT_NEAR(c[4].estimate, 0.075, 1e-3);
  // The laser noise is found from the residuals.
  EXPECT_NEAR(solution.point_sigma, 0.003, 0.0006);
  EXPECT_NEAR(solution.data_parameters, 3.0, 0.3);
}

TEST(PriorSolver, AWidePriorOnAWellSpreadSceneIsRt) {
  const SyntheticScene scene = GenerateSyntheticCorrespondences(NoisyOptions());
  const SolverResult rt = Ok(RunMethods(scene.observations, {"rt"}, SolverOptions())).front();
  TransformPrior prior;
  prior.parent_from_child = rt.depth_from_laser;
  prior.parent_from_child.translation += Eigen::Vector3d(0.02, -0.01, 0.03);
  prior.sigma_translation = Eigen::Vector3d::Constant(100.0);
  prior.sigma_rotation = Eigen::Vector3d::Constant(100.0);
  const PriorSolution solution = SolveWithPrior(scene.observations, prior, SolverOptions());
  EXPECT_LT(TranslationError(solution.result.depth_from_laser, rt.depth_from_laser), 1e-6);
  EXPECT_LT(RotationError(solution.result.depth_from_laser, rt.depth_from_laser), 1e-6);
  for (const PriorComponent& component : solution.components) EXPECT_EQ(component.source, "data");
  // The posterior is rt's covariance (both from the residuals' variance and J^T J).
  ASSERT_TRUE(rt.covariance && solution.result.covariance);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(std::sqrt((*solution.result.covariance)(i, i) / (*rt.covariance)(i, i)), 1.0, 0.02);
}

}  // namespace
}  // namespace lkcalib
