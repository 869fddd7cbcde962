// The dataset format `lkcalib-dataset/1` (datasets/README.md, docs/design.md): one folder with
// a manifest `dataset.yaml`, per pose a 16-bit depth PNG and a laser CSV, and for
// simulated data the ground truth. The same reader serves simulated, recorded and
// imported data; every problem is an InputError naming the file and the field.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lkcalib/geometry/plane.h"
#include "lkcalib/geometry/rigid_transform.h"
#include "lkcalib/sensor/depth_image.h"
#include "lkcalib/sensor/laser_scan.h"

namespace lkcalib {

inline constexpr char kDatasetFormat[] = "lkcalib-dataset/1";

struct PoseGroundTruth {
  Plane plane_in_depth;
  std::string mask;                  // relative path of the 8-bit mask PNG
  std::array<int, 2> laser_beams{};  // first and last beam index on the target
  // Relative path of the true obstacle ranges (index,angle,range; fusion scenarios):
  // per beam the nearest obstacle between the floor and the robot's height. Optional.
  std::string obstacle_ranges;
};

struct DatasetPose {
  int id = 0;
  // Relative paths; a recorded pose may have only one of them (the other device was not
  // given), never neither.
  std::string depth;
  std::string laser;
  std::string depth_raw;  // optional 11-bit disparity PNG
  // The Kinect's accelerometer when the pose was taken (m/s^2, libfreenect's axes,
  // freenect_get_mks_accel): the gravity's direction, up to the sign of each axis.
  std::optional<std::array<double, 3>> accelerometer;
  std::optional<RegionOfInterest> roi;
  std::optional<std::array<int, 2>> laser_beams;  // user's beam interval on the target
  std::optional<PoseGroundTruth> ground_truth;
};

struct Dataset {
  std::string folder;  // absolute or relative folder of the manifest
  std::string source;  // simulated / recorded / imported, free text
  // A dataset of one device (an import of laser scans or of depth only) leaves the other
  // device's block out; no pose then refers to that device.
  bool has_depth_camera = true;
  bool has_laser = true;
  DepthIntrinsics depth_camera;
  LaserGeometry laser;
  std::optional<RigidTransform> depth_from_laser;  // ground truth, simulated data only
  std::vector<DatasetPose> poses;
  std::string Path(const std::string& relative) const;
};

Dataset ReadDataset(const std::string& folder);
std::string FormatManifest(const Dataset& dataset);
void WriteManifest(const Dataset& dataset);

// One laser scan file: header line, then index,angle,range,intensity per beam (range
// empty when invalid).
LaserScanRecord ReadLaserCsv(const std::string& path, const LaserGeometry& geometry);
std::string FormatLaserCsv(const LaserScanRecord& scan);
// index,angle,range only (range empty when none): the true obstacle ranges of a
// simulated pose. ReadLaserCsv reads it back (intensities then all empty).
std::string FormatRangesCsv(const LaserScanRecord& scan);

// 16-bit depth PNG (0 = invalid); throws InputError on a bad file.
DepthImage ReadDepthPng(const std::string& path, const DepthIntrinsics& intrinsics);
void WritePng16(const std::string& path, int width, int height,
                const std::vector<std::uint16_t>& values);
void WritePng8(const std::string& path, int width, int height,
               const std::vector<std::uint8_t>& values);
std::vector<std::uint8_t> ReadPng8(const std::string& path, int width, int height);

}  // namespace lkcalib
