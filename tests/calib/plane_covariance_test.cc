// rt's covariance with planes that carry their own (calib/ceres_common.h): on scenes whose
// board planes are drawn with a known error, the stated covariance is the spread of the
// estimates; without the planes' term it understates it several times (the laser's
// noise alone), which is what a colour camera's PnP planes at 2-3 m are like.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "calib/test_scenes.h"

namespace lkcalib {
namespace {

TEST(PlaneCovariance, RtsCovarianceIsTheSpreadWhenThePlanesAreNoisy) {
  SyntheticOptions options = ExactOptions(3);
  options.range_noise = 0.001;
  const SyntheticScene scene = GenerateSyntheticCorrespondences(options);
  const double normal_sigma = 0.15 * M_PI / 180.0, distance_sigma = 0.002;
  std::mt19937_64 generator(9);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const int draws = 300;
  std::vector<Eigen::Matrix<double, 6, 1>> errors;
  Eigen::Matrix<double, 6, 6> stated = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> stated_laser_only = Eigen::Matrix<double, 6, 6>::Zero();
  const SolverResult reference =
      Ok(RunMethods(scene.observations, {"rt"}, SolverOptions())).front();
  for (int k = 0; k < draws; ++k) {
    std::vector<PoseObservation> noisy = scene.observations;
    for (PoseObservation& pose : noisy) {
      // The normal turned about a random axis across it, the distance moved.
      const Eigen::Vector3d n = pose.plane_in_camera.normal;
      const Eigen::Vector3d a = n.unitOrthogonal(), b = n.cross(a);
      const Eigen::Vector3d w = normal_sigma * (gauss(generator) * a + gauss(generator) * b);
      pose.plane_in_camera.normal = Eigen::AngleAxisd(w.norm(), w.normalized()) * n;
      pose.plane_in_camera.distance += distance_sigma * gauss(generator);
      Eigen::Matrix4d c = Eigen::Matrix4d::Zero();
      c.topLeftCorner<3, 3>() =
          normal_sigma * normal_sigma * (a * a.transpose() + b * b.transpose());
      c(3, 3) = distance_sigma * distance_sigma;
      pose.plane_covariance = c;
    }
    const SolverResult rt = Ok(RunMethods(noisy, {"rt"}, SolverOptions())).front();
    ASSERT_TRUE(rt.covariance.has_value());
    stated += *rt.covariance / draws;
    for (PoseObservation& pose : noisy) pose.plane_covariance.reset();
    stated_laser_only += *Ok(RunMethods(noisy, {"rt"}, SolverOptions())).front().covariance / draws;
    const Eigen::AngleAxisd turn(rt.depth_from_laser.rotation *
                                 scene.depth_from_laser.rotation.transpose());
    Eigen::Matrix<double, 6, 1> e;
    e << turn.angle() * turn.axis(),
        rt.depth_from_laser.translation - scene.depth_from_laser.translation;
    errors.push_back(e);
  }
  Eigen::Matrix<double, 6, 1> mean = Eigen::Matrix<double, 6, 1>::Zero();
  for (const auto& e : errors) mean += e / draws;
  for (int i = 0; i < 6; ++i) {
    double spread = 0.0;
    for (const auto& e : errors) spread += (e[i] - mean[i]) * (e[i] - mean[i]) / (draws - 1);
    EXPECT_NEAR(std::sqrt(spread / stated(i, i)), 1.0, 0.2) << "component " << i;
    EXPECT_GT(std::sqrt(spread / stated_laser_only(i, i)), 1.5) << "component " << i;
  }
  EXPECT_TRUE(reference.covariance.has_value());
}

}  // namespace
}  // namespace lkcalib
