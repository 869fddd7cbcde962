// A camera's intrinsics from views of a board (Zhang, "A flexible new technique for camera
// calibration", PAMI 2000), through OpenCV's calibrateCamera (pinhole with Brown-Conrady
// k1 k2 p1 p2 k3, "plumb_bob") or cv::fisheye::calibrate (equidistant k1..k4), with what a
// user needs to judge it: the RMS and per-view reprojection errors, the parameters'
// standard deviations (s^2 (J^T J)^-1 over the intrinsics and every view's pose, J of our
// own projection, sensor/pinhole_camera.h, s^2 = sum r^2 / (2 N - p) per residual
// coordinate; calibrateCamera's own divide by N - p and come out about 1.4 times larger,
// tests/vision), and
// warnings naming what the views do not cover: the image's corners and edges (a 3 x 3
// grid of cells with no board point), tilt (no view turned more than 20 deg from facing
// the camera: the focal length then trades against the distance), too few views.
#pragma once

#include <string>
#include <vector>

#include "lkcalib/io/target.h"
#include "lkcalib/sensor/pinhole_camera.h"
#include "lkcalib/vision/board_detection.h"

namespace lkcalib {

struct IntrinsicsView {
  int id = 0;  // the pose's id
  int points = 0;
  double rms_px = 0.0;    // this view's reprojection rms
  double tilt_deg = 0.0;  // the board's normal against the optical axis
};

struct IntrinsicsResult {
  PinholeCamera camera;
  double rms_px = 0.0;
  std::vector<IntrinsicsView> views;
  // 1-sigma of fx, fy, cx, cy (px) and the model's coefficients, in that order.
  std::vector<double> std_dev;
  std::vector<std::string> warnings;
};

// `detections[i]` belongs to pose `ids[i]`; not-found detections are left out. InputError
// (naming `source`) with fewer than 3 views, or when OpenCV fails.
IntrinsicsResult CalibrateIntrinsics(const std::vector<BoardDetection>& detections,
                                     const std::vector<int>& ids, const BoardTarget& target,
                                     int width, int height, LensDistortion model,
                                     const std::string& source);

// The parameters with their 1-sigma, the per-view errors and the warnings, for people.
std::string FormatIntrinsics(const IntrinsicsResult& result);

}  // namespace lkcalib
