#include "lkcalib/calib/observability.h"

#include <gtest/gtest.h>

#include <cmath>

#include "calib/test_scenes.h"
#include "lkcalib/common/error.h"
#include "testing/errors.h"

namespace lkcalib {
namespace {

ObservabilityOptions FromPosesYaml() {
  ObservabilityOptions options;
  options.source = "poses.yaml";
  return options;
}

std::string ErrorOf(const std::vector<PoseObservation>& observations) {
  return testing::InputErrorOf([&] { CheckObservability(observations, FromPosesYaml()); });
}

TEST(CheckObservability, AcceptsAWellSpreadScene) {
  EXPECT_NO_THROW(CheckObservability(GenerateSyntheticCorrespondences(NoisyOptions()).observations,
                                     FromPosesYaml()));
}

TEST(CheckObservability, RefusesFewerThanFivePoses) {
  SyntheticOptions options = ExactOptions();
  options.num_poses = 4;
  EXPECT_NE(ErrorOf(GenerateSyntheticCorrespondences(options).observations).find("at least 5"),
            std::string::npos);
}

TEST(CheckObservability, NamesTheDirectionWhenNormalsDoNotSpan3D) {
  // The ACFR-like case: the board only turns about the vertical axis, so every normal is
  // horizontal and the vertical (depth y) translation is unobservable.
  SyntheticOptions options = ExactOptions();
  options.rig_perturbation_deg = 0.0;
  std::vector<PoseObservation> observations =
      GenerateSyntheticCorrespondences(options).observations;
  for (PoseObservation& pose : observations) {
    pose.plane_in_camera.normal.y() = 0.0;
    pose.plane_in_camera.normal.normalize();
  }
  const std::string error = ErrorOf(observations);
  EXPECT_NE(error.find("do not span 3-D"), std::string::npos) << error;
  EXPECT_NE(error.find("[0.000, 1.000, 0.000]"), std::string::npos) << error;
  EXPECT_NE(error.find("translation along a"), std::string::npos) << error;
  EXPECT_EQ(error.rfind("poses.yaml: ", 0), 0u) << error;
}

TEST(CheckObservability, RefusesNearlyParallelNormals) {
  // Every target facing the camera square on: the normals differ by under a degree.
  std::vector<PoseObservation> observations =
      GenerateSyntheticCorrespondences(ExactOptions()).observations;
  for (size_t j = 0; j < observations.size(); ++j) {
    observations[j].plane_in_camera.normal =
        Eigen::Vector3d(0.01 * std::sin(j), 0.01 * std::cos(j), 1.0).normalized();
  }
  const std::string error = ErrorOf(observations);
  EXPECT_NE(error.find("nearly parallel"), std::string::npos) << error;
  EXPECT_NE(error.find("rotation about the common normal"), std::string::npos) << error;
}

TEST(CheckObservability, RefusesAPointLikeSegment) {
  std::vector<PoseObservation> observations =
      GenerateSyntheticCorrespondences(ExactOptions()).observations;
  observations[3].points_in_laser.assign(5, observations[3].points_in_laser.front());
  const std::string error = ErrorOf(observations);
  EXPECT_NE(error.find("pose 3: laser_points"), std::string::npos) << error;
}

}  // namespace
}  // namespace lkcalib
