// The one camera model of lkcalib: a pinhole with intrinsics K = [fx 0 cx; 0 fy cy; 0 0 1]
// and, optionally, lens distortion of the two models ROS's camera_info and OpenCV use:
//   Brown-Conrady ("plumb_bob", OpenCV's calib3d), coefficients k1 k2 p1 p2 k3:
//     x' = x (1 + k1 r^2 + k2 r^4 + k3 r^6) + 2 p1 x y + p2 (r^2 + 2 x^2)
//     y' = y (1 + k1 r^2 + k2 r^4 + k3 r^6) + p1 (r^2 + 2 y^2) + 2 p2 x y
//   equidistant fisheye ("equidistant", OpenCV's fisheye module), coefficients k1..k4:
//     theta = atan(r), theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8),
//     (x', y') = (theta_d / r) (x, y)
// with (x, y) = (X / Z, Y / Z) in the camera frame (x right, y down, z forward) and
// pixel (u, v) = (fx x' + cx, fy y' + cy). The depth camera, the simulator and the colour
// camera all use it; their own constants (the Kinect's baseline) are theirs.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace lkcalib {

enum class LensDistortion {
  kNone,          // "none" (a rectified image)
  kBrownConrady,  // "plumb_bob": k1 k2 p1 p2 k3
  kEquidistant,   // "equidistant": k1 k2 k3 k4
};

// "none", "plumb_bob", "equidistant" (camera_info's names); Parse is empty on another name.
std::string ToString(LensDistortion model);
std::optional<LensDistortion> ParseLensDistortion(const std::string& name);
// The coefficients the model reads: 5, 4, or 0 for none.
inline int CoefficientCount(LensDistortion model) {
  return model == LensDistortion::kBrownConrady ? 5 : model == LensDistortion::kEquidistant ? 4 : 0;
}

struct PinholeCamera {
  int width = 640, height = 480;
  double fx = 575.8157, fy = 575.8157, cx = 314.5, cy = 235.5;  // OpenNI's Kinect defaults
  LensDistortion distortion = LensDistortion::kNone;
  std::array<double, 5> coefficients{};  // in the model's order; unused ones 0

  // The distorted normalised coordinates of the undistorted (x, y), and their 2x2
  // Jacobian when `jacobian` is not null.
  Eigen::Vector2d Distort(const Eigen::Vector2d& xy, Eigen::Matrix2d* jacobian = nullptr) const;
  // The inverse of Distort by Newton's method; empty when it does not converge (a pixel
  // beyond where the model folds over).
  std::optional<Eigen::Vector2d> Undistort(const Eigen::Vector2d& distorted) const;

  // The pixel of a point in the camera frame (z > 0), and d(u, v)/d(X, Y, Z) when asked.
  Eigen::Vector2d Project(const Eigen::Vector3d& point_in_camera,
                          Eigen::Matrix<double, 2, 3>* jacobian = nullptr) const;
  // The ray (x, y, 1) of a pixel: the point at depth z is z times it. Empty where
  // Undistort is.
  std::optional<Eigen::Vector3d> Unproject(const Eigen::Vector2d& pixel) const;

  // Positive size (at most 16384) and focal lengths, finite principal point and
  // coefficients; `error` says which is not.
  bool Check(std::string* error) const;
};

// The undistorted rays (x, y) of every pixel of a camera with lens distortion (the point at
// depth z is z (x, y, 1)), row-major; NaN where Undistort does not converge. Kept for the
// last camera asked for on each thread (a capture's frames share one).
const std::vector<Eigen::Vector2d>& UndistortedRays(const PinholeCamera& camera);

}  // namespace lkcalib
