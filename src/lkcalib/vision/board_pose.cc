#include "lkcalib/vision/board_pose.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <opencv2/calib3d.hpp>

namespace lkcalib {

namespace {

// Residuals (projected - detected, 2 a point) and their Jacobian in (w, t).
double Reproject(const std::vector<Eigen::Vector3d>& board,
                 const std::vector<Eigen::Vector2d>& pixels, const PinholeCamera& camera,
                 const RigidTransform& pose, Eigen::VectorXd* residuals,
                 Eigen::MatrixXd* jacobian) {
  const size_t n = board.size();
  residuals->resize(2 * static_cast<Eigen::Index>(n));
  jacobian->resize(2 * static_cast<Eigen::Index>(n), 6);
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d rotated = pose.rotation * board[i];
    const Eigen::Vector3d p = rotated + pose.translation;
    if (p.z() <= 1e-9) return INFINITY;
    Eigen::Matrix<double, 2, 3> dpixel;
    const Eigen::Vector2d r = camera.Project(p, &dpixel) - pixels[i];
    const auto row = static_cast<Eigen::Index>(2 * i);
    residuals->segment<2>(row) = r;
    // d p / d w = -[R X]x (left perturbation), d p / d t = I.
    jacobian->block<2, 3>(row, 0) = -dpixel * Skew(rotated);
    jacobian->block<2, 3>(row, 3) = dpixel;
    sum += r.squaredNorm();
  }
  return sum;
}

}  // namespace

BoardPose EstimateBoardPose(const BoardDetection& detection, const BoardTarget& target,
                            const PinholeCamera& camera) {
  BoardPose pose;
  const std::vector<Eigen::Vector3d> all = target.Points();
  std::vector<Eigen::Vector3d> board;
  std::vector<Eigen::Vector2d> pixels;
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> normalised;
  for (size_t i = 0; i < detection.ids.size(); ++i) {
    const int id = detection.ids[i];
    if (id < 0 || id >= static_cast<int>(all.size())) continue;
    const std::optional<Eigen::Vector3d> ray = camera.Unproject(detection.pixels[i]);
    if (!ray) continue;
    board.push_back(all[static_cast<size_t>(id)]);
    pixels.push_back(detection.pixels[i]);
    object.emplace_back(board.back().x(), board.back().y(), 0.0);
    normalised.emplace_back(ray->x(), ray->y());
  }
  if (board.size() < 4) {
    pose.problem = std::to_string(board.size()) + " usable board points, at least 4 needed";
    return pose;
  }
  cv::Mat rvec, tvec;
  bool solved = false;
  try {
    solved = cv::solvePnP(object, normalised, cv::Mat::eye(3, 3, CV_64F), cv::noArray(), rvec, tvec,
                          false, cv::SOLVEPNP_IPPE);
  } catch (const cv::Exception&) {
    solved = false;  // collinear points
  }
  if (!solved) {
    pose.problem = "no board pose from the points (collinear, or fewer than four)";
    return pose;
  }
  const Eigen::Vector3d w0(rvec.at<double>(0), rvec.at<double>(1), rvec.at<double>(2));
  RigidTransform current;
  current.rotation = ExpRotation(w0);
  current.translation = Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  Eigen::VectorXd residuals;
  Eigen::MatrixXd jacobian;
  double cost = Reproject(board, pixels, camera, current, &residuals, &jacobian);
  if (!std::isfinite(cost)) {
    pose.problem = "the board's start pose puts points behind the camera";
    return pose;
  }
  double lambda = 1e-6;  // Levenberg's damping, relative to the diagonal
  for (int iteration = 0; iteration < 50; ++iteration) {
    Eigen::Matrix<double, 6, 6> normal = jacobian.transpose() * jacobian;
    const Eigen::Matrix<double, 6, 1> gradient = jacobian.transpose() * residuals;
    normal.diagonal() *= 1.0 + lambda;
    const Eigen::Matrix<double, 6, 1> step = -normal.ldlt().solve(gradient);
    RigidTransform next;
    next.rotation = ExpRotation(step.head<3>()) * current.rotation;
    next.translation = current.translation + step.tail<3>();
    Eigen::VectorXd next_residuals;
    Eigen::MatrixXd next_jacobian;
    const double next_cost =
        Reproject(board, pixels, camera, next, &next_residuals, &next_jacobian);
    if (std::isfinite(next_cost) && next_cost <= cost) {
      const bool small = cost - next_cost <= 1e-12 * (1.0 + cost) || step.norm() < 1e-12;
      current = next, residuals = next_residuals, jacobian = next_jacobian, cost = next_cost;
      lambda = std::max(lambda / 10.0, 1e-12);
      if (small) break;
    } else {
      lambda *= 10.0;
      if (lambda > 1e8) break;
    }
  }
  const auto n = static_cast<double>(board.size());
  pose.residuals_px.resize(board.size());
  for (size_t i = 0; i < board.size(); ++i)
    pose.residuals_px[i] = residuals.segment<2>(static_cast<Eigen::Index>(2 * i)).norm();
  pose.rms_px = std::sqrt(cost / n);
  const Eigen::Matrix<double, 6, 6> information = jacobian.transpose() * jacobian;
  Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(information);
  if (!lu.isInvertible()) {
    pose.problem = "the board's pose is not determined by its points";
    return pose;
  }
  const double dof = 2.0 * n - 6.0;
  const double variance = dof > 0.0 ? cost / dof : 0.0;
  pose.covariance = variance * lu.inverse();
  pose.camera_from_board = current;
  // The plane: the board's z axis through its origin, turned so that d >= 0.
  Eigen::Vector3d normal = current.rotation.col(2);
  double distance = normal.dot(current.translation);
  double sign = 1.0;
  if (distance < 0.0) sign = -1.0;
  normal *= sign, distance *= sign;
  pose.plane_in_camera = Plane{normal, distance};
  Eigen::Matrix<double, 4, 6> dplane = Eigen::Matrix<double, 4, 6>::Zero();
  dplane.block<3, 3>(0, 0) = -Skew(normal);  // dn = w x n = -[n]x w
  dplane.block<1, 3>(3, 0) = current.translation.transpose() * -Skew(normal);  // t . dn
  dplane.block<1, 3>(3, 3) = normal.transpose();
  pose.plane_covariance = dplane * pose.covariance * dplane.transpose();
  pose.normal_sigma = std::sqrt(std::max(0.0, pose.plane_covariance.block<3, 3>(0, 0).trace()));
  pose.distance_sigma = std::sqrt(std::max(0.0, pose.plane_covariance(3, 3)));
  pose.ok = true;
  return pose;
}

}  // namespace lkcalib
