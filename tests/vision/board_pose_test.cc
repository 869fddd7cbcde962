// EstimateBoardPose on exact projections with Gaussian pixel noise: the pose is unbiased
// and its stated covariance is the spread of the estimates (Monte Carlo, 400 draws).
#include "lkcalib/vision/board_pose.h"

#include <gtest/gtest.h>

#include <random>

#include "testing/board_images.h"

namespace lkcalib {
namespace {

TEST(BoardPose, CovarianceIsTheSpreadOfTheEstimates) {
  BoardTarget target;
  target.rows = 7, target.cols = 9, target.square = 0.03;
  PinholeCamera camera;
  camera.fx = 700, camera.fy = 702, camera.cx = 320, camera.cy = 240;
  camera.distortion = LensDistortion::kBrownConrady;
  camera.coefficients = {-0.1, 0.02, 0, 0, 0};
  const RigidTransform truth = testing::LookAtBoard({0.12, 0.09}, 1.1, 0.4, -0.2, 0.3);
  const std::vector<Eigen::Vector3d> points = target.Points();
  std::mt19937_64 generator(7);
  std::normal_distribution<double> noise(0.0, 0.3);  // px
  Eigen::Matrix<double, 6, 6> stated = Eigen::Matrix<double, 6, 6>::Zero();
  std::vector<Eigen::Matrix<double, 6, 1>> errors;
  std::vector<double> distances;
  double stated_distance_variance = 0.0;
  const int draws = 400;
  for (int k = 0; k < draws; ++k) {
    BoardDetection detection;
    detection.found = true;
    for (size_t i = 0; i < points.size(); ++i) {
      detection.ids.push_back(static_cast<int>(i));
      detection.pixels.push_back(camera.Project(truth * points[i]) +
                                 Eigen::Vector2d(noise(generator), noise(generator)));
    }
    const BoardPose pose = EstimateBoardPose(detection, target, camera);
    ASSERT_TRUE(pose.ok) << pose.problem;
    EXPECT_NEAR(pose.rms_px, 0.3 * std::sqrt(2.0 * (points.size() * 2 - 6) / (points.size() * 2.0)),
                0.08);
    const Eigen::AngleAxisd turn(pose.camera_from_board.rotation * truth.rotation.transpose());
    Eigen::Matrix<double, 6, 1> error;
    error << turn.angle() * turn.axis(), pose.camera_from_board.translation - truth.translation;
    errors.push_back(error);
    stated += pose.covariance / draws;
    distances.push_back(pose.plane_in_camera.distance);
    stated_distance_variance += pose.distance_sigma * pose.distance_sigma / draws;
  }
  Eigen::Matrix<double, 6, 6> spread = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> mean = Eigen::Matrix<double, 6, 1>::Zero();
  for (const auto& e : errors) mean += e / draws;
  for (const auto& e : errors) spread += (e - mean) * (e - mean).transpose() / (draws - 1);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(std::sqrt(spread(i, i) / stated(i, i)), 1.0, 0.12) << "component " << i;
    EXPECT_LT(std::abs(mean(i)), 4.0 * std::sqrt(stated(i, i) / draws)) << "bias, component " << i;
  }
  double distance_mean = 0.0, distance_variance = 0.0;
  for (double d : distances) distance_mean += d / draws;
  for (double d : distances)
    distance_variance += (d - distance_mean) * (d - distance_mean) / (draws - 1);
  EXPECT_NEAR(std::sqrt(distance_variance / stated_distance_variance), 1.0, 0.12);
}

TEST(BoardPose, TooFewOrCollinearPointsAreAProblemNotAPose) {
  BoardTarget target;
  target.rows = 3, target.cols = 4, target.square = 0.05;
  PinholeCamera camera;
  const RigidTransform truth = testing::LookAtBoard({0.075, 0.05}, 1.0, 0.2, 0.1);
  const std::vector<Eigen::Vector3d> points = target.Points();
  BoardDetection line;
  line.found = true;
  for (int i = 0; i < 4; ++i) {  // the first row only
    line.ids.push_back(i);
    line.pixels.push_back(camera.Project(truth * points[static_cast<size_t>(i)]));
  }
  const BoardPose collinear = EstimateBoardPose(line, target, camera);
  EXPECT_FALSE(collinear.ok);
  EXPECT_FALSE(collinear.problem.empty());
  line.ids.resize(3), line.pixels.resize(3);
  const BoardPose few = EstimateBoardPose(line, target, camera);
  EXPECT_FALSE(few.ok);
  EXPECT_NE(few.problem.find("at least 4"), std::string::npos) << few.problem;
}

}  // namespace
}  // namespace lkcalib
