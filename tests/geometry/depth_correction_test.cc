#include "lkcalib/geometry/depth_correction.h"

#include <gtest/gtest.h>

namespace lkcalib {
namespace {

TEST(DepthCorrection, CorrectingTheForwardModelGivesTheTruePlaneBack) {
  const double baseline = 0.075, fx = 575.8157;
  for (const DepthCorrection& unit : {DepthCorrection{1.0, 0.0}, DepthCorrection{1.031, 0.0},
                                      DepthCorrection{1.0, -0.4}, DepthCorrection{0.987, 0.33}}) {
    for (const Plane& truth : {Plane{Eigen::Vector3d(0, 0, 1), 2.0},
                               Plane{Eigen::Vector3d(0.5, -0.2, 0.84).normalized(), 1.3},
                               Plane{Eigen::Vector3d(-0.7, 0.1, 0.7).normalized(), 3.1}}) {
      const Plane measured = MeasuredPlane(truth, unit, baseline * fx);
      const Plane back = CorrectPlane(measured, unit, baseline * fx);
      EXPECT_NEAR((back.normal - truth.normal).norm(), 0.0, 1e-12);
      EXPECT_NEAR(back.distance, truth.distance, 1e-12);
    }
  }
}

TEST(DepthCorrection, APureScaleMovesTheDistanceAndTiltsTheNormal) {
  // s > 1: the unit reads disparities too large, so the wall at 2 m reads closer.
  const Plane wall{Eigen::Vector3d(0, 0, 1), 2.0};
  const Plane measured = MeasuredPlane(wall, DepthCorrection{1.025, 0.0}, 0.075 * 575.8157);
  EXPECT_NEAR(measured.distance, 2.0 / 1.025, 1e-12);
  const Plane tilted{Eigen::Vector3d(0.6, 0, 0.8), 2.0};
  const Plane seen = MeasuredPlane(tilted, DepthCorrection{1.025, 0.0}, 0.075 * 575.8157);
  EXPECT_GT(std::abs(seen.normal.dot(tilted.normal) - 1.0), 1e-6);  // the tilt changes too
}

// Points of a measured plane, each corrected on its own (what extract --depth-correction
// does to the cloud), lie on the plane CorrectPlane gives: the two forms agree.
TEST(DepthCorrection, CorrectedPointsLieOnTheCorrectedPlane) {
  const double bf = 0.075 * 575.8157;
  const DepthCorrection unit{1.019, -0.27};
  const Plane truth{Eigen::Vector3d(0.3, -0.25, 0.92).normalized(), 2.2};
  const Plane measured = MeasuredPlane(truth, unit, bf);
  for (const double x : {-0.4, 0.0, 0.35}) {
    for (const double y : {-0.3, 0.2}) {
      // The measured plane's point on the nominal ray (x, y, 1).
      const Eigen::Vector3d ray(x, y, 1.0);
      const Eigen::Vector3d point = ray * (measured.distance / measured.normal.dot(ray));
      Eigen::Vector3d corrected;
      ASSERT_TRUE(CorrectPoint(point, unit, bf, &corrected));
      EXPECT_NEAR(truth.normal.dot(corrected) - truth.distance, 0.0, 1e-12);
      // The same pixel: its true ray is (x / s, y / s, 1).
      EXPECT_NEAR(corrected.x() / corrected.z(), x / unit.scale, 1e-12);
    }
  }
  Eigen::Vector3d unused;
  EXPECT_FALSE(CorrectPoint(Eigen::Vector3d(0, 0, 0), unit, bf, &unused));
  // Beyond the offset's horizon (1 / z_m <= c) there is no finite depth.
  EXPECT_FALSE(CorrectPoint(Eigen::Vector3d(0, 0, 500.0), DepthCorrection{1.0, 0.5}, bf, &unused));
}

}  // namespace
}  // namespace lkcalib
