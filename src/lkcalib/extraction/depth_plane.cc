#include "lkcalib/extraction/depth_plane.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_plane.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "lkcalib/extraction/pcl_plane_model.h"

namespace lkcalib {

bool PlaneExtractionOptions::Check(std::string* error) const {
  if (!(distance_threshold > 0) || max_iterations <= 0 || min_inliers < 3 ||
      ransac_sample_points < 0) {
    *error =
        "expected plane_threshold > 0, ransac_iterations > 0, min_inliers >= 3, "
        "ransac_sample_points >= 0";
    return false;
  }
  return true;
}

namespace {

// One row's pixels back-projected, valid or not (the caller keeps the valid ones): z = value
// x scale, x = z (u - c_u) / f_u, y = z (v - c_v) / f_v. Built for AVX-512 too and chosen
// at run time (the same IEEE operations a lane: the same bits).
__attribute__((target_clones("avx512f", "default"))) void BackProjectRow(
    const std::uint16_t* __restrict values, int columns, int u_begin, int v, double depth_scale,
    double cx, double cy, double fx, double fy, double* __restrict x, double* __restrict y,
    double* __restrict z) {
  const double y_factor = v - cy;
  for (int i = 0; i < columns; ++i) {
    const double depth = values[i] * depth_scale;
    z[i] = depth;
    x[i] = depth * (u_begin + i - cx) / fx;
    y[i] = depth * y_factor / fy;
  }
}

// Whether each point is within `threshold` of the plane a x + b y + c z + w = 0 as PCL's
// model measures it, |(a, b, c) . p + w| / |(a, b, c)| (Eigen's dot of a 3-vector sums
// (a x + b y) + c z). Built for AVX-512 too and chosen at run time (the same bits).
__attribute__((target_clones("avx512f", "default"))) void NearPlane(const double* __restrict points,
                                                                    size_t count, double a,
                                                                    double b, double c, double w,
                                                                    double norm, double threshold,
                                                                    std::uint8_t* __restrict near) {
  for (size_t i = 0; i < count; ++i) {
    const double* p = points + 3 * i;
    near[i] = std::abs((a * p[0] + b * p[1]) + c * p[2] + w) / norm <= threshold ? 1 : 0;
  }
}

}  // namespace

std::vector<Eigen::Vector3d> BackProject(const DepthImage& depth, const DepthIntrinsics& k,
                                         const std::optional<RegionOfInterest>& roi) {
  std::vector<Eigen::Vector3d> points;
  // A box needs no test per pixel: only its rows and columns are visited (same order).
  int u_begin = 0, v_begin = 0, u_end = depth.width, v_end = depth.height;
  const bool box = roi && roi->box;
  if (box) {
    u_begin = std::max(0, (*roi->box)[0]);
    v_begin = std::max(0, (*roi->box)[1]);
    u_end = std::min(depth.width, (*roi->box)[2] + 1);
    v_end = std::min(depth.height, (*roi->box)[3] + 1);
  }
  points.reserve(static_cast<size_t>(std::max(0, u_end - u_begin)) *
                 static_cast<size_t>(std::max(0, v_end - v_begin)));
  const bool polygon = roi && !box;
  if (k.distortion != LensDistortion::kNone) {
    // Each pixel on its undistorted ray (a real unit's lens: the Kinect toolbox's dkc).
    const std::vector<Eigen::Vector2d>& rays = UndistortedRays(k);
    points.resize(points.capacity());
    size_t kept = 0;
    for (int v = v_begin; v < v_end; ++v) {
      for (int u = u_begin; u < u_end; ++u) {
        const size_t i = static_cast<size_t>(v) * depth.width + u;
        const std::uint16_t value = depth.values[i];
        if (value == 0 || (polygon && !roi->Contains(u, v)) || u >= k.width || v >= k.height)
          continue;
        const Eigen::Vector2d& ray = rays[static_cast<size_t>(v) * k.width + u];
        if (!std::isfinite(ray.x())) continue;
        const double z = value * k.depth_scale;
        points[kept++] = Eigen::Vector3d(z * ray.x(), z * ray.y(), z);
      }
    }
    points.resize(kept);
    return points;
  }
  const int columns = std::max(0, u_end - u_begin);
  std::vector<double> xs(columns), ys(columns), zs(columns);
  // Every pixel's point is written at `kept`, which moves on only past a valid one.
  points.resize(points.capacity());
  size_t kept = 0;
  for (int v = v_begin; v < v_end; ++v) {
    const std::uint16_t* const row = depth.values.data() + static_cast<size_t>(v) * depth.width;
    BackProjectRow(row + u_begin, columns, u_begin, v, k.depth_scale, k.cx, k.cy, k.fx, k.fy,
                   xs.data(), ys.data(), zs.data());
    Eigen::Vector3d* const out = points.data();
    for (int i = 0; i < columns; ++i) {
      out[kept] = Eigen::Vector3d(xs[i], ys[i], zs[i]);
      const bool valid = row[u_begin + i] != 0 && (!polygon || roi->Contains(u_begin + i, v));
      kept += valid ? 1 : 0;
    }
  }
  points.resize(kept);
  return points;
}

PlaneFit FitPlaneLeastSquares(const std::vector<Eigen::Vector3d>& points,
                              const std::vector<int>& members) {
  // The plane through their centroid normal to the direction of least spread. The sums are
  // Eigen's (centroid += p; scatter += q q^T, entry by entry) in the same order, the six
  // distinct entries of the symmetric scatter only.
  double cx = 0, cy = 0, cz = 0;
  for (int index : members) {
    const Eigen::Vector3d& p = points[index];
    cx += p.x();
    cy += p.y();
    cz += p.z();
  }
  const double count = static_cast<double>(members.size());
  const Eigen::Vector3d centroid(cx / count, cy / count, cz / count);
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  for (int index : members) {
    const Eigen::Vector3d& p = points[index];
    const double qx = p.x() - centroid.x(), qy = p.y() - centroid.y(), qz = p.z() - centroid.z();
    xx += qx * qx;
    xy += qx * qy;
    xz += qx * qz;
    yy += qy * qy;
    yz += qy * qz;
    zz += qz * qz;
  }
  Eigen::Matrix3d scatter;
  scatter << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  const Eigen::Vector3d normal = solver.eigenvectors().col(0).normalized();
  PlaneFit fit;
  fit.plane_in_depth = Plane{normal, normal.dot(centroid)}.Canonical();
  fit.num_points = fit.num_inliers = static_cast<int>(members.size());
  fit.inlier_ratio = 1.0;
  fit.centroid = centroid;
  fit.rms = std::sqrt(std::max(0.0, solver.eigenvalues()(0)) / fit.num_inliers);
  return fit;
}

Eigen::Matrix4d PlaneFitCovariance(const std::vector<Eigen::Vector3d>& points,
                                   const std::vector<int>& members) {
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();
  if (members.size() < 4) return covariance;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int index : members) centroid += points[index];
  const double count = static_cast<double>(members.size());
  centroid /= count;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (int index : members) {
    const Eigen::Vector3d q = points[index] - centroid;
    scatter += q * q.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  const Eigen::Vector3d spread = solver.eigenvalues().cwiseMax(0.0);
  if (!(spread(1) > 0.0)) return covariance;
  const double variance = spread(0) / (count - 3.0);
  // Columns: the plane's change per unit tilt about e1, about e2, per unit shift along n.
  Eigen::Matrix<double, 4, 3> change = Eigen::Matrix<double, 4, 3>::Zero();
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d e = solver.eigenvectors().col(k + 1);
    change.block<3, 1>(0, k) = e;
    change(3, k) = e.dot(centroid);
  }
  change(3, 2) = 1.0;
  const Eigen::Vector3d parts(variance / spread(1), variance / spread(2), variance / count);
  // (The same for either sign of the plane: (n, d) -> (-n, -d) leaves it unchanged.)
  return change * parts.asDiagonal() * change.transpose();
}

std::optional<PlaneFit> FitPlaneRansac(const std::vector<Eigen::Vector3d>& points,
                                       const PlaneExtractionOptions& options,
                                       std::vector<int>* inlier_indices) {
  if (static_cast<int>(points.size()) < options.min_inliers) return std::nullopt;
  // The points RANSAC scores: all, or an even stride through them.
  const size_t stride =
      options.ransac_sample_points > 0 &&
              points.size() > static_cast<size_t>(options.ransac_sample_points)
          ? (points.size() + options.ransac_sample_points - 1) / options.ransac_sample_points
          : 1;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.size() / stride + 1);
  for (size_t i = 0; i < points.size(); i += stride) {
    const Eigen::Vector3d& p = points[i];
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                   static_cast<float>(p.z())));
  }
  // PCL's RANSAC on PCL's plane model, as pcl::SACSegmentation (SACMODEL_PLANE, SAC_RANSAC,
  // no coefficient optimisation) runs them, without linking pcl_segmentation (and what it
  // pulls in: ~70 ms at start-up). Deterministic: the model and the sampler are seeded
  // with a fixed value unless asked for random seeds, which we never do.
  // (PclPlaneModel: PCL's plane model, its inlier count without a store stall.)
  PclPlaneModel::Ptr model(new PclPlaneModel(cloud, /*random=*/false));
  pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, options.distance_threshold);
  ransac.setMaxIterations(options.max_iterations);
  struct {
    std::vector<int> indices;
  } inliers;
  if (ransac.computeModel(0)) {
    if (stride == 1) {
      pcl::Indices found;
      ransac.getInliers(found);
      inliers.indices.assign(found.begin(), found.end());
    } else {
      // The winning hypothesis's inliers among every point, as PCL's plane model measures
      // them (|a x + b y + c z + d| with a unit normal).
      Eigen::VectorXf coefficients;
      ransac.getModelCoefficients(coefficients);
      const Eigen::Vector3d normal = coefficients.head<3>().cast<double>();
      const double norm = normal.norm();
      if (norm > 0) {
        static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "packed points");
        std::vector<std::uint8_t> near(points.size());
        NearPlane(points.data()->data(), points.size(), normal.x(), normal.y(), normal.z(),
                  coefficients(3), norm, options.distance_threshold, near.data());
        inliers.indices.reserve(points.size());
        for (size_t i = 0; i < points.size(); ++i) {
          if (near[i]) inliers.indices.push_back(static_cast<int>(i));
        }
      }
    }
  }
  if (static_cast<int>(inliers.indices.size()) < options.min_inliers) return std::nullopt;

  PlaneFit fit = FitPlaneLeastSquares(points, inliers.indices);
  fit.num_points = static_cast<int>(points.size());
  fit.inlier_ratio = static_cast<double>(fit.num_inliers) / fit.num_points;
  if (inlier_indices) inlier_indices->swap(inliers.indices);
  return fit;
}

std::optional<PlaneFit> FitTargetPlane(const std::vector<Eigen::Vector3d>& points,
                                       const PlaneExtractionOptions& options,
                                       std::vector<int>* inliers) {
  const double min_cosine = std::cos(options.max_view_angle_deg * 3.14159265358979323846 / 180.0);
  // The points still unexplained: in the first round all of them (no copy); after it, their
  // indices into `points` and a copy of them for RANSAC.
  std::vector<int> remaining;
  std::vector<Eigen::Vector3d> subset;
  std::optional<PlaneFit> best;
  std::vector<int> best_inliers;
  std::vector<int> found;
  for (int round = 0; round < options.max_planes; ++round) {
    const bool all = round == 0;
    const size_t left = all ? points.size() : remaining.size();
    // No later plane can have more inliers than the points left: the best stays best.
    if (best && static_cast<int>(left) <= best->num_inliers) break;
    const std::vector<Eigen::Vector3d>& current = all ? points : subset;
    const std::optional<PlaneFit> fit = FitPlaneRansac(current, options, &found);
    if (!fit) break;
    const double facing = std::abs(fit->plane_in_depth.normal.dot(fit->centroid.normalized()));
    if (facing >= min_cosine && (!best || fit->num_inliers > best->num_inliers)) {
      best = fit;
      best->num_points = static_cast<int>(points.size());
      best->inlier_ratio = static_cast<double>(best->num_inliers) / best->num_points;
      best_inliers.clear();
      for (int i : found) best_inliers.push_back(all ? i : remaining[i]);
    }
    // The next round's points, unless there is none or it could not beat the best.
    const size_t next_left = left - found.size();
    if (round + 1 >= options.max_planes ||
        (best && static_cast<int>(next_left) <= best->num_inliers))
      break;
    std::vector<char> taken(left, 0);
    for (int i : found) taken[i] = 1;
    std::vector<int> next;
    next.reserve(next_left);
    for (size_t i = 0; i < left; ++i) {
      if (!taken[i]) next.push_back(all ? static_cast<int>(i) : remaining[i]);
    }
    remaining.swap(next);
    subset.clear();
    subset.reserve(remaining.size());
    for (int index : remaining) subset.push_back(points[index]);
  }
  if (best && inliers) {
    // Already ascending (taken in index order from an ascending list): sorted only if not.
    if (!std::is_sorted(best_inliers.begin(), best_inliers.end()))
      std::sort(best_inliers.begin(), best_inliers.end());
    *inliers = best_inliers;
  }
  return best;
}

}  // namespace lkcalib
