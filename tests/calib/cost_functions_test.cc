#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>
#include <gtest/gtest.h>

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
  const Eigen::Vector3d p = f.rotation * Eigen::Vector3d(f.point.x(), f.point.y(), 0.0) + f.translation;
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
  EXPECT_FALSE(BeamResidualValue<double>(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), normal,
                                         1.0, Eigen::Vector2d(1.0, 0.5), &residual));
}

}  // namespace
}  // namespace lkcalib
