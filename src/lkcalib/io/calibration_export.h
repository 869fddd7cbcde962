// A calibration in the forms a robot's description takes (issue "Recordings in,
// calibrations out"): a URDF fixed joint, the static_transform_publisher command lines of
// ROS 1 and ROS 2, and a YAML block with the covariance in ROS's order. The transform is
// the child frame's pose in the parent frame: by default the laser (child, `laser`) in the
// depth camera's optical frame (parent, `camera_depth_optical_frame`), i.e.
// depth_from_laser, p_parent = R p_child + t; `inverse` exports laser_from_depth with the
// frames swapped, its covariance propagated.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "lkcalib/geometry/rigid_transform.h"

namespace lkcalib {

enum class ExportFormat { kUrdf, kRos1Tf, kRos2Tf, kYaml };

struct ExportOptions {
  ExportFormat format = ExportFormat::kYaml;
  std::string parent_frame;  // empty: the default of the direction
  std::string child_frame;
  bool inverse = false;
  // The calibration's camera frame (`parent_frame:` of the file): `depth` exports from
  // camera_depth_optical_frame, `camera` from camera_color_optical_frame.
  std::string camera_frame = "depth";
};

// "urdf", "ros1-tf", "ros2-tf" or "yaml"; empty when it is none of them.
std::optional<ExportFormat> ParseExportFormat(const std::string& text);

// URDF's fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Vector3d RollPitchYaw(const Eigen::Matrix3d& rotation);

// The covariance of (rotation vector of a left perturbation R' = Exp(w) R, t) of the
// inverse transform (R^T, -R^T t): w' = -R^T w, t' = -R^T dt - R^T [t]x w.
Eigen::Matrix<double, 6, 6> InverseCovariance(const RigidTransform& transform,
                                              const Eigen::Matrix<double, 6, 6>& covariance);

// The text of `format` for depth_from_laser (and its covariance, used by the YAML form);
// `method` and `source` are named in comments.
std::string FormatExport(const RigidTransform& depth_from_laser,
                         const std::optional<Eigen::Matrix<double, 6, 6>>& covariance,
                         const ExportOptions& options, const std::string& method,
                         const std::string& source);

}  // namespace lkcalib
