#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "lkcalib/calib/cost_functions/beam.h"
#include "lkcalib/calib/cost_functions/orthogonal.h"

namespace lkcalib {
namespace {

struct Fixture {
  Eigen::Vector3d normal = Eigen::Vector3d(0.2, -0.3, 0.93).normalized();
  double distance = 1.7;
  Eigen::Vector2d point = Eigen::Vector2d(1.6, 0.4);
  Eigen::Quaterniond rotation =
      Eigen::Quaterniond(Eigen::AngleAxisd(1.9, Eigen::Vector3d(0.4, -1, 0.3).normalized()));
  Eigen::Vector3d translation = Eigen::Vector3d(0.05, 0.12, -0.03);
};

void ExpectJacobiansMatchNumeric(ceres::CostFunction* cost, Fixture& f) {
  std::unique_ptr<ceres::CostFunction> owned(cost);
  ceres::EigenQuaternionManifold quaternion_manifold;
  const std::vector<const ceres::Manifold*> manifolds = {&quaternion_manifold, nullptr};
  ceres::NumericDiffOptions numeric_options;
  ceres::GradientChecker checker(owned.get(), &manifolds, numeric_options);
  ceres::GradientChecker::ProbeResults results;
  const double* parameters[] = {f.rotation.coeffs().data(), f.translation.data()};
  EXPECT_TRUE(checker.Probe(parameters, 1e-7, &results)) << results.error_log;
}

TEST(OrthogonalResidual, AutoDiffVersusNumericDiff) {
  Fixture f;
  ExpectJacobiansMatchNumeric(OrthogonalResidual::Create(f.normal, f.distance, f.point), f);
}

TEST(BeamResidual, AutoDiffVersusNumericDiff) {
  Fixture f;
  ExpectJacobiansMatchNumeric(BeamResidual::Create(f.normal, f.distance, f.point), f);
}

TEST(OrthogonalResidual, IsTheSignedPointToPlaneDistance) {
  Fixture f;
  const Eigen::Vector3d point_in_depth =
      f.rotation * Eigen::Vector3d(f.point.x(), f.point.y(), 0.0) + f.translation;
  double residual = 0.0;
  OrthogonalResidual functor(f.normal, f.distance, f.point);
  ASSERT_TRUE(functor(f.rotation.coeffs().data(), f.translation.data(), &residual));
  EXPECT_NEAR(residual, f.normal.dot(point_in_depth) - f.distance, 1e-15);
}

TEST(BeamResidual, MatchesTheGeometricDefinition) {
  // d_b = || p - (s + e r) || with s = t, r = p - s, e = (d - n.s) / (n.r): the corrected
  // form of the paper's beam metric.
  Fixture f;
  const Eigen::Vector3d p =
      f.rotation * Eigen::Vector3d(f.point.x(), f.point.y(), 0.0) + f.translation;
  const Eigen::Vector3d s = f.translation;
  const Eigen::Vector3d r = p - s;
  const double e = (f.distance - f.normal.dot(s)) / f.normal.dot(r);
  const double expected = (p - (s + e * r)).norm();
  double residual = 0.0;
  BeamResidual functor(f.normal, f.distance, f.point);
  ASSERT_TRUE(functor(f.rotation.coeffs().data(), f.translation.data(), &residual));
  EXPECT_NEAR(std::abs(residual), expected, 1e-14);
  // And the point s + e r lies on the plane.
  EXPECT_NEAR(f.normal.dot(s + e * r), f.distance, 1e-14);
}

TEST(BeamResidual, RefusesARayParallelToThePlane) {
  // Plane containing the ray direction: n . r = 0.
  const Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double residual = 0.0;
  EXPECT_FALSE(BeamDistance<double>(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), normal,
                                    1.0, Eigen::Vector2d(1.0, 0.5), &residual));
}

}  // namespace
}  // namespace lkcalib

namespace lkcalib {
namespace {

PoseObservation NoisyPose() {
  PoseObservation pose;
  pose.plane_in_camera = Plane{Eigen::Vector3d(0.2, -0.3, 0.93).normalized(), 1.7};
  for (int i = 0; i < 40; ++i) {
    pose.points_in_laser.emplace_back(1.5 + 0.01 * i + 0.003 * std::sin(7.0 * i), -0.3 + 0.015 * i);
  }
  return pose;
}

TEST(OrthogonalPoseResidual, SquaredNormPlusConstantIsThePointwiseCost) {
  const Fixture f;
  const PoseObservation pose = NoisyPose();
  const CompressedPose compressed = CompressPose(pose);
  double compressed_residuals[3];
  ASSERT_TRUE(OrthogonalPoseResidual(compressed)(f.rotation.coeffs().data(), f.translation.data(),
                                                 compressed_residuals));
  double pointwise = 0.0;
  for (const Eigen::Vector2d& point : pose.points_in_laser) {
    double residual = 0.0;
    OrthogonalResidual(pose.plane_in_camera.normal, pose.plane_in_camera.distance, point)(
        f.rotation.coeffs().data(), f.translation.data(), &residual);
    pointwise += residual * residual;
  }
  const double compressed_cost = Eigen::Map<Eigen::Vector3d>(compressed_residuals).squaredNorm();
  EXPECT_NEAR(compressed_cost + compressed.constant, pointwise, 1e-12 * pointwise);
}

TEST(OrthogonalPoseResidual, AutoDiffVersusNumericDiff) {
  Fixture f;
  ExpectJacobiansMatchNumeric(OrthogonalPoseResidual::Create(CompressPose(NoisyPose())), f);
}

TEST(BeamPoseResidual, EqualsThePointwiseResiduals) {
  Fixture f;
  const PoseObservation pose = NoisyPose();
  std::unique_ptr<ceres::CostFunction> cost(BeamPoseResidual::Create(
      pose.plane_in_camera.normal, pose.plane_in_camera.distance, pose.points_in_laser));
  std::vector<double> residuals(pose.points_in_laser.size());
  const double* parameters[] = {f.rotation.coeffs().data(), f.translation.data()};
  ASSERT_TRUE(cost->Evaluate(parameters, residuals.data(), nullptr));
  for (size_t i = 0; i < pose.points_in_laser.size(); ++i) {
    double expected = 0.0;
    BeamResidual(pose.plane_in_camera.normal, pose.plane_in_camera.distance,
                 pose.points_in_laser[i])(f.rotation.coeffs().data(), f.translation.data(),
                                          &expected);
    EXPECT_DOUBLE_EQ(residuals[i], expected) << i;
  }
  ExpectJacobiansMatchNumeric(cost.release(), f);
}

}  // namespace
}  // namespace lkcalib
