// The rig of laser, depth camera and colour camera (calib/rig.h) and the camera-to-camera
// transform from shared planes (calib/plane_registration.h), on synthetic boards of the
// paper's sampler: the depth planes exact (their error is not in rt's model), the colour
// planes with a stated Gaussian error and its covariance, the laser's range noise 10 mm,
// and the same scans seen against both cameras' planes (one laser).
#include "lkcalib/calib/rig.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <iostream>
#include <random>

#include "calib/plane_map.h"
#include "lkcalib/calib/plane_registration.h"
#include "lkcalib/common/error.h"
#include "lkcalib/geometry/transform_error.h"
#include "lkcalib/synthetic/synthetic_correspondences.h"

namespace lkcalib {
namespace {

constexpr double kDegree = M_PI / 180.0;

RigidTransform TrueCameraFromDepth() {
  RigidTransform t;
  t.rotation = Eigen::AngleAxisd(0.6 * kDegree, Eigen::Vector3d(0.2, -0.9, 0.3).normalized())
                   .toRotationMatrix();
  t.translation = Eigen::Vector3d(-0.025, 0.004, 0.002);
  return t;
}

using testing::MapPlane;

struct Rig {
  RigidTransform depth_from_laser;
  RigidTransform camera_from_depth = TrueCameraFromDepth();
  std::vector<PoseObservation> depth, color;
};

// Normal error 0.1 deg about each axis, distance 1.5 mm: about a board's PnP plane at 2 m.
Rig MakeRig(std::uint64_t seed, int poses = 16) {
  SyntheticOptions options;
  options.num_poses = poses;
  options.range_noise = 0.01;
  options.seed = seed;
  const SyntheticScene scene = GenerateSyntheticCorrespondences(options);
  Rig rig;
  rig.depth_from_laser = scene.depth_from_laser;
  rig.depth = scene.observations;
  std::mt19937_64 generator(seed + 1000);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double normal_sigma = 0.1 * kDegree;
  const double distance_sigma = 0.0015;
  for (const PoseObservation& depth_pose : scene.observations) {
    PoseObservation pose = depth_pose;
    const Plane exact = MapPlane(rig.camera_from_depth, depth_pose.plane_in_camera);
    const Eigen::Vector3d w(gauss(generator), gauss(generator), gauss(generator));
    pose.plane_in_camera.normal = ExpRotation(normal_sigma * w) * exact.normal;
    pose.plane_in_camera.distance = exact.distance + distance_sigma * gauss(generator);
    const Eigen::Vector3d& n = exact.normal;
    Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();
    covariance.topLeftCorner<3, 3>() =
        normal_sigma * normal_sigma * (Eigen::Matrix3d::Identity() - n * n.transpose());
    covariance(3, 3) = distance_sigma * distance_sigma;
    pose.plane_covariance = covariance;
    rig.color.push_back(pose);
  }
  return rig;
}

TEST(PlaneRegistration, RecoversTheTransformFromExactPlanes) {
  const Rig rig = MakeRig(3);
  std::vector<PlanePair> pairs;
  for (const PoseObservation& pose : rig.depth) {
    pairs.push_back(
        {pose.id, pose.plane_in_camera, MapPlane(rig.camera_from_depth, pose.plane_in_camera)});
  }
  std::string failure;
  const auto registration = RegisterPlanes(pairs, 2.5, &failure);
  ASSERT_TRUE(registration) << failure;
  const TransformError error = ErrorBetween(registration->b_from_a, rig.camera_from_depth);
  EXPECT_LT(error.rotation_rad, 1e-9);
  EXPECT_LT(error.translation_m, 1e-9);
}

TEST(PlaneRegistration, RefusesTooFewPlanesAndParallelNormals) {
  std::vector<PlanePair> pairs;
  for (int j = 0; j < 6; ++j) {
    const Plane plane{Eigen::Vector3d(std::sin(0.1 * j), 0.0, std::cos(0.1 * j)), 1.0 + 0.1 * j};
    pairs.push_back({j, plane, plane});
  }
  std::string failure;
  EXPECT_FALSE(RegisterPlanes(pairs, 2.5, &failure));
  EXPECT_NE(failure.find("do not span 3-D"), std::string::npos) << failure;
  pairs.resize(3);
  EXPECT_FALSE(RegisterPlanes(pairs, 2.5, &failure));
  EXPECT_NE(failure.find("needs 4"), std::string::npos) << failure;
}

TEST(Rig, JointLinksAreNearTheTruthAndTheLoopCloses) {
  const Rig rig = MakeRig(5);
  const RigSolution solution = SolveRig(rig.depth, rig.color, {}, RigOptions());
  EXPECT_TRUE(solution.loop.agrees) << solution.verdict;
  EXPECT_NE(solution.verdict.find("the loop closes"), std::string::npos) << solution.verdict;
  const RigidTransform truths[3] = {rig.depth_from_laser, rig.camera_from_depth,
                                    rig.camera_from_depth * rig.depth_from_laser};
  for (int k = 0; k < 3; ++k) {
    const TransformError error = ErrorBetween(solution.joint[k].transform, truths[k]);
    const Matrix6d& covariance = solution.joint[k].covariance;
    const double rotation_sigma = std::sqrt(covariance.topLeftCorner<3, 3>().trace());
    const double translation_sigma = std::sqrt(covariance.bottomRightCorner<3, 3>().trace());
    EXPECT_LT(error.rotation_rad, 4 * rotation_sigma) << kRigLinkNames[k];
    EXPECT_LT(error.translation_m, 4 * translation_sigma) << kRigLinkNames[k];
    // The joint estimate knows camera_from_laser better than its own block does (the depth
    // camera's planes and the laser's points add to it); the other two links it knows
    // about as well as their blocks (their blocks' sigmas take the depth planes as exact,
    // the joint estimate gives them their share of the plane pairs' residuals).
    std::cout << kRigLinkNames[k] << ": joint / separate covariance trace "
              << covariance.trace() / solution.separate[k].covariance.trace() << "\n";
    EXPECT_LE(covariance.trace(),
              solution.separate[k].covariance.trace() * (k == kCameraFromLaser ? 1.0 : 1.5))
        << kRigLinkNames[k];
  }
  EXPECT_EQ(solution.poses.size(), 16u);
  for (const RigPoseCheck& pose : solution.poses) EXPECT_LT(pose.Worst(), 3.5) << pose.id;
}

// The covariances are honest: over 60 captures, the healthy loop fails its 1 % test rarely
// (it is conservative: the shared laser noise partly cancels) and its chi2 is not far below
// 6 on average either (a covariance many times too large would never fail); the joint
// links' errors against the truth, in their own covariance, average about 6 too.
TEST(Rig, TheCovariancesHoldOverManyCaptures) {
  int failures = 0;
  double loop_chi2 = 0.0;
  double joint_chi2[3] = {0.0, 0.0, 0.0};
  const int trials = 60;
  for (int trial = 0; trial < trials; ++trial) {
    const Rig rig = MakeRig(100 + trial);
    const RigSolution solution = SolveRig(rig.depth, rig.color, {}, RigOptions());
    failures += solution.loop.agrees ? 0 : 1;
    loop_chi2 += solution.loop.chi2;
    const RigidTransform truths[3] = {rig.depth_from_laser, rig.camera_from_depth,
                                      rig.camera_from_depth * rig.depth_from_laser};
    for (int k = 0; k < 3; ++k) {
      Vector6d delta;
      delta << LogRotation(solution.joint[k].transform.rotation * truths[k].rotation.transpose()),
          solution.joint[k].transform.translation - truths[k].translation;
      joint_chi2[k] += delta.dot(solution.joint[k].covariance.ldlt().solve(delta));
    }
  }
  EXPECT_LE(failures, 3);
  EXPECT_GT(loop_chi2 / trials, 1.0);
  EXPECT_LT(loop_chi2 / trials, 9.0);
  for (int k = 0; k < 3; ++k) {
    std::cout << kRigLinkNames[k] << ": mean chi2 of the joint error " << joint_chi2[k] / trials
              << " (6 expected)\n";
    EXPECT_GT(joint_chi2[k] / trials, 6.0 / 1.6) << kRigLinkNames[k];
    EXPECT_LT(joint_chi2[k] / trials, 6.0 * 1.6) << kRigLinkNames[k];
  }
}

// A given link that is off is named, and the ones that are right are not.
TEST(Rig, ACorruptedGivenLinkIsNamed) {
  const Rig rig = MakeRig(7);
  RigidTransform bent = rig.camera_from_depth;
  bent.rotation = Eigen::AngleAxisd(1.0 * kDegree, Eigen::Vector3d::UnitY()) * bent.rotation;
  const std::vector<GivenLink> given = {{kCameraFromDepth, bent, "factory.yaml"},
                                        {kDepthFromLaser, rig.depth_from_laser, "earlier.yaml"}};
  const RigSolution solution = SolveRig(rig.depth, rig.color, given, RigOptions());
  ASSERT_EQ(solution.given.size(), 2u);
  EXPECT_FALSE(solution.given[0].against_data.agrees);
  EXPECT_FALSE(solution.given[0].loop_with_it.agrees);
  EXPECT_TRUE(solution.given[1].against_data.agrees) << solution.given[1].against_data.chi2;
  EXPECT_NE(solution.verdict.find("camera_from_depth as given (factory.yaml) is off"),
            std::string::npos)
      << solution.verdict;
  EXPECT_EQ(solution.verdict.find("depth_from_laser as given"), std::string::npos)
      << solution.verdict;

  RigidTransform moved = rig.depth_from_laser;
  moved.translation.z() += 0.02;
  const RigSolution second =
      SolveRig(rig.depth, rig.color, {{kDepthFromLaser, moved, "earlier.yaml"}}, RigOptions());
  EXPECT_NE(second.verdict.find("depth_from_laser as given (earlier.yaml) is off"),
            std::string::npos)
      << second.verdict;
}

// Data that break the loop (the laser moved between the depth capture and the colour one:
// its points against the colour planes turned 1 deg and shifted 2 cm in the scan plane)
// are found, and the message says that one loop cannot tell which link is off.
TEST(Rig, ABrokenLoopIsReported) {
  Rig rig = MakeRig(9);
  const Eigen::Rotation2Dd turn(1.0 * kDegree);
  for (PoseObservation& pose : rig.color) {
    for (Eigen::Vector2d& p : pose.points_in_laser) p = turn * p + Eigen::Vector2d(0.02, 0.0);
  }
  const RigSolution solution = SolveRig(rig.depth, rig.color, {}, RigOptions());
  EXPECT_FALSE(solution.loop.agrees);
  EXPECT_NE(solution.verdict.find("cannot say which is off"), std::string::npos)
      << solution.verdict;
}

// A pose whose colour frame is from another moment is left out, and no other; a smaller
// disagreement stays in and shows in its pose check.
TEST(Rig, APoseSeenAtAnotherMomentByOneCameraIsLeftOut) {
  Rig rig = MakeRig(11);
  // Pose 4's colour frame from a moment the board had turned 3 deg and moved 3 cm.
  RigidTransform moved;
  moved.rotation = Eigen::AngleAxisd(3.0 * kDegree, Eigen::Vector3d::UnitY()).toRotationMatrix();
  moved.translation = Eigen::Vector3d(0.0, 0.0, 0.03);
  rig.color[4].plane_in_camera = MapPlane(moved, rig.color[4].plane_in_camera);
  const RigSolution solution = SolveRig(rig.depth, rig.color, {}, RigOptions());
  ASSERT_EQ(solution.rejected.size(), 1u);
  EXPECT_EQ(solution.rejected[0].id, rig.color[4].id);
  EXPECT_GT(solution.rejected[0].z, 10.0);
  EXPECT_EQ(solution.poses.size(), 15u);
  EXPECT_TRUE(solution.loop.agrees) << solution.verdict;
  for (const RigPoseCheck& pose : solution.poses) EXPECT_LT(pose.Worst(), 3.5) << pose.id;
  // Turned 0.2 deg only (about 2 of the pairs' sigmas): kept, and seen by its check.
  Rig mild = MakeRig(11);
  moved.rotation = Eigen::AngleAxisd(0.2 * kDegree, Eigen::Vector3d::UnitY()).toRotationMatrix();
  moved.translation.setZero();
  mild.color[4].plane_in_camera = MapPlane(moved, mild.color[4].plane_in_camera);
  const RigSolution kept = SolveRig(mild.depth, mild.color, {}, RigOptions());
  EXPECT_TRUE(kept.rejected.empty());
  for (const RigPoseCheck& pose : kept.poses) {
    if (pose.id == mild.color[4].id) EXPECT_GT(pose.normal, 1.0);
  }
}

TEST(Rig, TooFewSharedPosesIsAnInputError) {
  Rig rig = MakeRig(13);
  for (size_t j = 3; j < rig.color.size(); ++j) rig.color[j].id += 100;
  RigOptions options;
  options.depth_source = "depth.yaml";
  options.color_source = "color.yaml";
  try {
    SolveRig(rig.depth, rig.color, {}, options);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("depth.yaml and color.yaml: 3 plane(s)"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace lkcalib
