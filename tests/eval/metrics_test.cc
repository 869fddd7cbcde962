#include "lkcalib/eval/metrics.h"

#include <gtest/gtest.h>

#include "lkcalib/eval/calibration_report.h"
#include "lkcalib/synthetic/synthetic_correspondences.h"

namespace lkcalib {
namespace {

TEST(ComputePointErrors, ZeroAtTheTruthAndBeamAtLeastOrthogonal) {
  SyntheticOptions options;
  const SyntheticScene scene = GenerateSyntheticCorrespondences(options);
  for (const PointError& error : ComputePointErrors(scene.observations, scene.depth_from_laser)) {
    EXPECT_NEAR(error.orthogonal, 0.0, 1e-12);
    EXPECT_NEAR(error.beam, 0.0, 1e-12);
  }
  RigidTransform shifted = scene.depth_from_laser;
  shifted.translation.z() += 0.05;
  const std::vector<PointError> errors = ComputePointErrors(scene.observations, shifted);
  ASSERT_EQ(errors.size(), static_cast<size_t>(CountPoints(scene.observations)));
  for (const PointError& error : errors) {
    // The beam metric is the orthogonal one divided by the cosine of incidence.
    EXPECT_GE(std::abs(error.beam), std::abs(error.orthogonal) - 1e-15);
  }
}

TEST(ComputePoseRms, KnownOffsetGivesKnownRms) {
  // One plane z = 2 in the depth frame, laser frame = depth frame: an offset of t_z = 0.1
  // gives an orthogonal error of 0.1 at every point.
  PoseObservation pose;
  pose.id = 4;
  pose.plane_in_camera = Plane{Eigen::Vector3d::UnitZ(), 2.0};
  RigidTransform depth_from_laser;
  depth_from_laser.rotation << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // laser y -> depth z
  depth_from_laser.translation = Eigen::Vector3d(0, 0, 0.1);
  pose.points_in_laser = {{-0.3, 2.0}, {0.0, 2.0}, {0.4, 2.0}};
  const std::vector<PoseRms> rms = ComputePoseRms({pose}, depth_from_laser);
  ASSERT_EQ(rms.size(), 1u);
  EXPECT_EQ(rms[0].pose_id, 4);
  EXPECT_NEAR(rms[0].orthogonal, 0.1, 1e-15);
}

TEST(CalibrationReport, TableAndYamlNameEveryMethodAndPose) {
  SyntheticOptions options;
  options.range_noise = 0.01;
  options.num_poses = 6;
  const SyntheticScene scene = GenerateSyntheticCorrespondences(options);
  SolverResult result;
  result.method = "rt";
  result.depth_from_laser = scene.depth_from_laser;
  result.converged = true;
  std::vector<PoseObservation> used(scene.observations.begin(), scene.observations.begin() + 5);
  const CalibrationReport report = BuildCalibrationReport(scene.observations, used, {result});
  EXPECT_EQ(report.poses_used, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(report.poses_rejected, (std::vector<int>{5}));
  const std::string table = FormatTable(report);
  EXPECT_NE(table.find("Orthog."), std::string::npos);
  EXPECT_NE(table.find("rejected poses [5]"), std::string::npos);
  const std::string yaml = FormatCalibrationYaml(report);
  EXPECT_NE(yaml.find("format: lkcalib-calibration/1"), std::string::npos);
  EXPECT_NE(yaml.find("poses_rejected: [5]"), std::string::npos);
  EXPECT_NE(yaml.find("- {id: 5, orthogonal:"), std::string::npos);
  EXPECT_EQ(yaml.find("nan"), std::string::npos);
}

}  // namespace
}  // namespace lkcalib
