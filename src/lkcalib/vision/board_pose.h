// The board's pose in a camera from its detected points (perspective-n-point), and the
// board's plane in the camera's frame with its covariance: the camera-side input of the
// Zhang-Pless camera-laser calibration (Zhang & Pless, IROS 2004, Sec. 3: the plane from
// the board's extrinsic, N = -R3 (R3^T t)).
//
// The start is OpenCV's solvePnP (SOLVEPNP_IPPE, the planar case) on undistorted
// normalised points; the pose is then refined by Gauss-Newton on the pixel reprojection
// error through sensor/pinhole_camera.h's model and Jacobian, with the rotation perturbed on
// the left, R = exp([w]x) R0. The covariance of (w, t), in the calibration file's
// `rx ry rz tx ty tz` layout, is s^2 (J^T J)^-1 with s^2 = sum r^2 / (2 N - 6) the
// residuals' variance (Hartley & Zisserman, 2nd ed., Sec. 5.2.3); the plane's
// (n, d) covariance follows to first order: dn = w x n, dd = dn . t + n . dt.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lkcalib/geometry/plane.h"
#include "lkcalib/geometry/rigid_transform.h"
#include "lkcalib/io/target.h"
#include "lkcalib/sensor/pinhole_camera.h"
#include "lkcalib/vision/board_detection.h"

namespace lkcalib {

struct BoardPose {
  bool ok = false;
  std::string problem;
  RigidTransform camera_from_board;
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();  // w, t
  Plane plane_in_camera;                                                         // d >= 0
  Eigen::Matrix4d plane_covariance = Eigen::Matrix4d::Zero();                    // nx ny nz d
  std::vector<double> residuals_px;  // per point, |projected - detected|
  double rms_px = 0.0;
  // 1-sigma of the plane: the normal's angle (rad) and the distance (m).
  double normal_sigma = 0.0, distance_sigma = 0.0;
};

BoardPose EstimateBoardPose(const BoardDetection& detection, const BoardTarget& target,
                            const PinholeCamera& camera);

}  // namespace lkcalib
