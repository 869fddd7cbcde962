// The three ROS messages a calibration capture is made of, as plain structs shared by
// every recording reader (ROS1 bags, ROS2 MCAP): sensor_msgs/LaserScan, sensor_msgs/Image
// and sensor_msgs/CameraInfo (the fields lkcalib uses, with the messages' own units), and
// their conversion into the dataset's laser scan, 16-bit depth image and intrinsics.
// Depth encodings follow REP-118: 16UC1 in millimetres, 32FC1 in metres; a laser range
// that is NaN, infinite or outside [range_min, range_max] is an invalid beam (REP-117).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "lkcalib/sensor/depth_image.h"
#include "lkcalib/sensor/laser_scan.h"

namespace lkcalib {

struct LaserScanMessage {
  std::string frame_id;
  float angle_min = 0, angle_max = 0, angle_increment = 0;  // rad
  float time_increment = 0, scan_time = 0;                  // s
  float range_min = 0, range_max = 0;                       // m
  std::vector<float> ranges, intensities;
};

struct ImageMessage {
  std::string frame_id;
  std::uint32_t height = 0, width = 0;
  std::string encoding;
  std::uint8_t is_bigendian = 0;
  std::uint32_t step = 0;  // bytes a row
  std::vector<std::uint8_t> data;
};

struct CameraInfoMessage {
  std::string frame_id;
  std::uint32_t height = 0, width = 0;
  std::string distortion_model;
  std::vector<double> d;
  std::array<double, 9> k{};  // row-major intrinsic matrix
};

// The scan's geometry (beams = ranges.size()). `where` names the message in errors.
LaserGeometry LaserGeometryOf(const LaserScanMessage& scan, const std::string& where);
// The scan's ranges (metres) with NaN, +-inf and ranges outside [range_min, range_max]
// invalid; intensities when the message has one per beam.
LaserScanRecord ToLaserScan(const LaserScanMessage& scan, const LaserGeometry& geometry);
// A 16UC1 (millimetres) or 32FC1 (metres, rounded to the millimetre; NaN, non-positive
// and beyond 65.535 m invalid) image as the dataset's 16-bit millimetre depth. Throws
// InputError naming `where` on another encoding or a data size that does not match.
DepthImage ToDepthImage(const ImageMessage& image, const std::string& where);
// InputError naming `where` unless K is finite with positive focal lengths; `hint` ends the
// message's note on uncalibrated cameras (what to run instead).
void RequireFocalLengths(const CameraInfoMessage& info, const std::string& where,
                         const std::string& hint = "");
// fx, fy, cx, cy from K; the size from the message. `baseline` is not in CameraInfo.
DepthIntrinsics ToDepthIntrinsics(const CameraInfoMessage& info, double baseline,
                                  const std::string& where);

}  // namespace lkcalib
