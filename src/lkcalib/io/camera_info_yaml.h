// Camera intrinsics in the camera_info YAML that ROS's camera_calibration writes and
// camera_calibration_parsers reads (image_common, parse_yml.cpp): image_width,
// image_height, camera_name, camera_matrix, distortion_model, distortion_coefficients,
// rectification_matrix and projection_matrix, each matrix as {rows, cols, data}. What that
// reader accepts, this one does, into sensor/pinhole_camera.h's model: distortion_model may
// be left out (plumb_bob, as there), camera_name too; plumb_bob takes up to 5 coefficients
// (k1 k2 p1 p2 k3, the missing ones 0), equidistant exactly 4, none only zeros;
// rectification_matrix and projection_matrix may be left out (a monocular camera). What
// the model cannot hold is refused naming the field: another distortion model
// (rational_polynomial), skew, a camera matrix whose last row is not [0 0 1].
#pragma once

#include <array>
#include <string>

#include "lkcalib/sensor/pinhole_camera.h"

namespace lkcalib {

struct CameraInfoFile {
  std::string camera_name = "unknown";  // camera_calibration_parsers' default
  PinholeCamera camera;
  // As in the file when present, else identity and [K | 0] (a monocular camera).
  std::array<double, 9> rectification{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::array<double, 12> projection{};
};

// InputError "FILE: FIELD: expected ..., got ..." on a bad file.
CameraInfoFile ReadCameraInfoYaml(const std::string& path);
CameraInfoFile ParseCameraInfoYaml(const std::string& text, const std::string& source);

// The file camera_calibration writes for a monocular camera: R the identity, P = [K | 0].
std::string FormatCameraInfoYaml(const std::string& camera_name, const PinholeCamera& camera);

}  // namespace lkcalib
