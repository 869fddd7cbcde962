#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "lkcalib/common/random.h"
#include "lkcalib/extraction/depth_plane.h"
#include "lkcalib/extraction/laser_line.h"

namespace lkcalib {
namespace {

// A tilted target plane in front of the camera plus a floor below it, both noisy.
std::vector<Eigen::Vector3d> TargetAndFloor(const Plane& target, int* target_points) {
  Random random(5);
  std::vector<Eigen::Vector3d> points;
  const Eigen::Vector3d centre = target.distance * target.normal;
  const Eigen::Vector3d a = target.normal.unitOrthogonal(), b = target.normal.cross(a);
  for (int i = 0; i < 3000; ++i) {
    points.push_back(centre + random.Uniform(-0.4, 0.4) * a + random.Uniform(-0.4, 0.4) * b +
                     random.Gaussian(0.005) * target.normal);
  }
  *target_points = static_cast<int>(points.size());
  for (int i = 0; i < 2500; ++i) {  // floor 0.55 m below the camera (y down)
    points.emplace_back(random.Uniform(-1.5, 1.5), 0.55 + random.Gaussian(0.005),
                        random.Uniform(1.0, 4.0));
  }
  return points;
}

TEST(FitTargetPlane, FindsTheTargetNotTheFloor) {
  const Plane truth = Plane{Eigen::Vector3d(0.3, -0.2, 1.0).normalized(), 2.0}.Canonical();
  int target_points = 0;
  const std::vector<Eigen::Vector3d> points = TargetAndFloor(truth, &target_points);
  const std::optional<PlaneFit> fit = FitTargetPlane(points, PlaneExtractionOptions());
  ASSERT_TRUE(fit.has_value());
  EXPECT_LT(std::acos(std::min(1.0, fit->plane_in_depth.normal.dot(truth.normal))), 0.01);
  EXPECT_NEAR(fit->plane_in_depth.distance, truth.distance, 0.005);
  EXPECT_NEAR(fit->num_inliers, target_points, 0.02 * target_points);  // floor points at the join
  EXPECT_GT(fit->inlier_ratio, 0.5);
}

// The plane's stated covariance (PlaneFitCovariance) is the spread of its fits: over 400
// patches of 300 independent noisy points, off the optical axis (so d moves with the tilts),
// the mean chi2 of the fit's error (n, d) against it, on its 3 degrees of freedom, is 3.
TEST(PlaneFitCovariance, IsTheSpreadOfTheFits) {
  const Plane truth = Plane{Eigen::Vector3d(0.3, -0.2, 1.0).normalized(), 2.0}.Canonical();
  const Eigen::Vector3d a = truth.normal.unitOrthogonal(), b = truth.normal.cross(a);
  const Eigen::Vector3d centre = truth.distance * truth.normal + 0.5 * a - 0.3 * b;
  Random random(11);
  double sum = 0.0;
  const int trials = 400;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<Eigen::Vector3d> points;
    std::vector<int> members;
    for (int i = 0; i < 300; ++i) {
      points.push_back(centre + random.Uniform(-0.3, 0.3) * a + random.Uniform(-0.15, 0.15) * b +
                       random.Gaussian(0.004) * truth.normal);
      members.push_back(i);
    }
    const PlaneFit fit = FitPlaneLeastSquares(points, members);
    const Eigen::Matrix4d covariance = PlaneFitCovariance(points, members);
    // The error in the tangent directions a, b and along d (the normal's length is fixed).
    const Eigen::Vector3d error(fit.plane_in_depth.normal.dot(a), fit.plane_in_depth.normal.dot(b),
                                fit.plane_in_depth.distance - truth.distance);
    Eigen::Matrix<double, 3, 4> to_error = Eigen::Matrix<double, 3, 4>::Zero();
    to_error.block<1, 3>(0, 0) = a.transpose();
    to_error.block<1, 3>(1, 0) = b.transpose();
    to_error(2, 3) = 1.0;
    const Eigen::Matrix3d stated = to_error * covariance * to_error.transpose();
    sum += error.dot(stated.ldlt().solve(error));
  }
  EXPECT_NEAR(sum / trials, 3.0, 0.45);
  EXPECT_EQ(PlaneFitCovariance({Eigen::Vector3d(0, 0, 1)}, {0}), Eigen::Matrix4d::Zero());
}

TEST(FitPlaneRansac, TooFewPointsGiveNothing) {
  EXPECT_FALSE(FitPlaneRansac({Eigen::Vector3d(0, 0, 1)}, PlaneExtractionOptions()).has_value());
}

LaserScanRecord ScanOfWallAndTarget() {
  // A wall at x = 4 m and a target segment from (2, -0.4) to (2.2, 0.4).
  LaserScanRecord scan;
  Random random(3);
  for (int beam = 0; beam < 682; ++beam) {
    const double angle = -2.0862 + beam * 0.0061359;
    const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
    scan.angles.push_back(angle);
    scan.intensities.push_back(std::nullopt);
    // Target line through p0 with direction u.
    const Eigen::Vector2d p0(2.0, -0.4), u = Eigen::Vector2d(0.2, 0.8).normalized();
    const Eigen::Vector2d n(-u.y(), u.x());
    const double t_target = n.dot(p0) / n.dot(d);
    const Eigen::Vector2d hit = t_target * d;
    const double along = (hit - p0).dot(u);
    if (t_target > 0 && along >= 0 && along <= std::hypot(0.2, 0.8)) {
      scan.ranges.push_back(t_target + random.Gaussian(0.005));
    } else if (d.x() > 0.2) {
      scan.ranges.push_back(4.0 / d.x() + random.Gaussian(0.01));
    } else {
      scan.ranges.push_back(std::nullopt);
    }
  }
  return scan;
}

TEST(FindTargetBeams, PicksTheSegmentNearTheDepthPlane) {
  const LaserScanRecord scan = ScanOfWallAndTarget();
  // The depth plane's centroid: ~2.1 m ahead, straight on (depth z forward).
  const std::optional<std::array<int, 2>> beams =
      FindTargetBeams(scan, Eigen::Vector3d(0.0, 0.1, 2.1), LineExtractionOptions());
  ASSERT_TRUE(beams.has_value());
  for (int beam = (*beams)[0]; beam <= (*beams)[1]; ++beam) {
    ASSERT_TRUE(scan.ranges[beam].has_value());
    EXPECT_LT(*scan.ranges[beam], 2.6) << beam;
  }
  const std::optional<LineFit> line = FitLine(scan, *beams, LineExtractionOptions());
  ASSERT_TRUE(line.has_value());
  EXPECT_LT(line->rms, 0.01);
  // Projected points lie exactly on the fitted line.
  const Eigen::Vector2d normal(-line->direction.y(), line->direction.x());
  for (const Eigen::Vector2d& p : line->points)
    EXPECT_NEAR((p - line->point).dot(normal), 0.0, 1e-12);
}

// The target's beams broken up (crenels of a steep chessboard beyond the RANSAC threshold):
// the straight wall far behind and to the side is no substitute; the pose has no segment.
TEST(FindTargetBeams, AFarStraightWallIsNotTakenForTheTarget) {
  LaserScanRecord scan = ScanOfWallAndTarget();
  int target = 0;
  for (size_t beam = 0; beam < scan.ranges.size(); ++beam) {
    if (scan.ranges[beam] && *scan.ranges[beam] < 2.6) {
      if ((target++ / 5) % 2) *scan.ranges[beam] += 0.25;  // squares of 5 beams, 25 cm long
    }
  }
  ASSERT_GT(target, 20);
  EXPECT_FALSE(
      FindTargetBeams(scan, Eigen::Vector3d(0.0, 0.1, 2.1), LineExtractionOptions()).has_value());
  // Without the gate the wall would win.
  LineExtractionOptions ungated;
  ungated.max_bearing_error_deg = 180.0;
  ungated.max_range_error_fraction = 10.0;
  const auto wall = FindTargetBeams(scan, Eigen::Vector3d(0.0, 0.1, 2.1), ungated);
  ASSERT_TRUE(wall.has_value());
  EXPECT_GT(*scan.ranges[(*wall)[0]], 3.5);
}

}  // namespace
}  // namespace lkcalib
