// Depth side of the paper's Section 2.2: the user's rough region of the target in a depth
// image is back-projected with the pinhole model (Eq. 1 with R_K = I, t_K = 0: x = z (u -
// c_u) / f_u, y = z (v - c_v) / f_v), the target plane found by PCL's RANSAC
// (SACSegmentation, SACMODEL_PLANE) and refined by least squares on its inliers.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lkcalib/geometry/plane.h"
#include "lkcalib/sensor/depth_image.h"

namespace lkcalib {

struct PlaneExtractionOptions {
  double distance_threshold = 0.02;  // RANSAC inlier distance, metres
  int max_iterations = 1000;
  // RANSAC hypotheses are scored on at most this many points of the region (an even
  // stride through it, 0 = all); the winner's inliers are then taken from every point and
  // refined by least squares. A Kinect ROI has ~80 000 points: scoring them all made the
  // plane 90 % of a simulated trial's extraction for no gain in the fit.
  int ransac_sample_points = 5000;
  int min_inliers = 200;
  int max_planes = 3;
  double max_view_angle_deg = 70.0;
  bool Check(std::string* error) const;
};

struct PlaneFit {
  Plane plane_in_depth;  // n . p = d, d >= 0
  int num_points = 0;    // valid points in the region
  int num_inliers = 0;
  double inlier_ratio = 0.0;
  double rms = 0.0;  // of the inliers about the refined plane, metres
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // of the inliers
};

// Valid depth pixels inside the region (the whole image when there is none), metres.
std::vector<Eigen::Vector3d> BackProject(const DepthImage& depth, const DepthIntrinsics& intrinsics,
                                         const std::optional<RegionOfInterest>& roi);

// The target's plane in a user's region: up to `max_planes` planes found one after the
// other by RANSAC (each on what the previous left); of those that face the camera (normal
// within max_view_angle_deg of the line of sight to their centroid — the floor and the
// side walls are seen at grazing angles) the largest wins. `inliers` (optional) gets the winner's
// indices into `points`.
std::optional<PlaneFit> FitTargetPlane(const std::vector<Eigen::Vector3d>& points,
                                       const PlaneExtractionOptions& options,
                                       std::vector<int>* inliers = nullptr);

// The least-squares plane of points[members] (members not empty): through their centroid,
// normal to their direction of least spread; num_points = num_inliers = members' count.
PlaneFit FitPlaneLeastSquares(const std::vector<Eigen::Vector3d>& points,
                              const std::vector<int>& members);

// The covariance of a least-squares plane's (nx, ny, nz, d) from its own points, the
// residuals taken as independent with one variance (Weingarten, Gruener & Siegwart, "Probabilistic
// plane fitting in 3D and an application to robotic mapping", ICRA 2004, Sec. III): with the
// scatter's eigenvalues l0 <= l1 <= l2 and eigenvectors e0 = n, e1, e2, sigma^2 = l0 / (N - 3),
// the tilts about e1, e2 have variance sigma^2 / l1, sigma^2 / l2, the offset along n at the
// centroid c sigma^2 / N, and d = n . c moves with a tilt by e_k . c. A depth camera's noise is
// correlated between neighbouring pixels and grows with range: this is the plane's
// uncertainty up to a factor common to a capture, which the plane pairs estimate (calib/
// depth_unit_registration.h). Zero for fewer than 4 members.
Eigen::Matrix4d PlaneFitCovariance(const std::vector<Eigen::Vector3d>& points,
                                   const std::vector<int>& members);

// One RANSAC plane refined by least squares. Empty when too few points or inliers;
// `inliers` (optional) gets the inlier indices.
std::optional<PlaneFit> FitPlaneRansac(const std::vector<Eigen::Vector3d>& points,
                                       const PlaneExtractionOptions& options,
                                       std::vector<int>* inliers = nullptr);

}  // namespace lkcalib
