#include "lkcalib/geometry/rigid_transform.h"

#include <gtest/gtest.h>

#include "lkcalib/geometry/plane.h"

namespace lkcalib {
namespace {

TEST(ProjectToRotation, KeepsARotation) {
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  EXPECT_TRUE(ProjectToRotation(rotation).isApprox(rotation, 1e-14));
}

TEST(ProjectToRotation, ReflectionGetsDeterminantPlusOne) {
  Eigen::Matrix3d reflection = Eigen::Matrix3d::Identity();
  reflection(2, 2) = -1.0;
  const Eigen::Matrix3d projected = ProjectToRotation(reflection * 1.3);
  EXPECT_NEAR(projected.determinant(), 1.0, 1e-12);
  EXPECT_TRUE((projected.transpose() * projected).isIdentity(1e-12));
}

TEST(ProjectToRotation, NoisyMatrixToNearestRotation) {
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(-1.2, Eigen::Vector3d(0.3, -1, 0.2).normalized()).toRotationMatrix();
  Eigen::Matrix3d noisy = rotation;
  noisy(0, 1) += 1e-3;
  noisy(2, 0) -= 2e-3;
  const Eigen::Matrix3d projected = ProjectToRotation(noisy);
  EXPECT_NEAR(projected.determinant(), 1.0, 1e-12);
  EXPECT_LT(RotationAngleBetween(projected, rotation), 3e-3);
}

TEST(RotationAngleBetween, SmallAndLargeAngles) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -1, 2).normalized();
  for (double angle : {1e-9, 1e-4, 0.5, 3.0}) {
    const Eigen::Matrix3d a = Eigen::AngleAxisd(0.3, axis.unitOrthogonal()).toRotationMatrix();
    const Eigen::Matrix3d b = a * Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    EXPECT_NEAR(RotationAngleBetween(a, b), angle, 1e-12 + 1e-9 * angle) << angle;
  }
}

TEST(RigidTransform, InverseComposesToIdentity) {
  RigidTransform depth_from_laser;
  depth_from_laser.rotation = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()).toRotationMatrix();
  depth_from_laser.translation = Eigen::Vector3d(0.1, -0.2, 0.3);
  const Eigen::Vector3d point(1.0, 2.0, 3.0);
  EXPECT_TRUE((depth_from_laser.Inverse() * (depth_from_laser * point)).isApprox(point, 1e-14));
}

TEST(Plane, CanonicalHasPositiveDistanceAndUnitNormal) {
  const Plane plane = Plane{Eigen::Vector3d(0, 0, -2), -4}.Canonical();
  EXPECT_TRUE(plane.normal.isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_DOUBLE_EQ(plane.distance, 2.0);
  EXPECT_DOUBLE_EQ(plane.SignedDistance(Eigen::Vector3d(5, 5, 3)), 1.0);
}

}  // namespace
}  // namespace lkcalib
