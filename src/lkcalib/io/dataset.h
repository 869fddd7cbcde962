// The dataset format `lkcalib-dataset/1` (datasets/README.md, design.md): one folder with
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

namespace lkcalib {

inline constexpr char kDatasetFormat[] = "lkcalib-dataset/1";

struct DepthIntrinsics {
  int width = 640, height = 480;
  double fx = 575.8157, fy = 575.8157, cx = 314.5, cy = 235.5;
  double baseline = 0.075;
  double depth_scale = 0.001;  // PNG value x scale = metres
};

struct LaserGeometry {
  double angle_min = -2.0862;
  double angle_increment = 0.0061359;
  int beams = 682;
  double range_min = 0.02, range_max = 5.6;
};

// The user's rough selection of the target in a depth image: a box [u_min, v_min,
// u_max, v_max] (pixels, inclusive) or a polygon of (u, v) vertices.
struct RegionOfInterest {
  std::optional<std::array<int, 4>> box;
  std::vector<std::array<double, 2>> polygon;
  bool Contains(double u, double v) const;
};

struct PoseGroundTruth {
  Plane plane_in_depth;
  std::string mask;                  // relative path of the 8-bit mask PNG
  std::array<int, 2> laser_beams{};  // first and last beam index on the target
};

struct DatasetPose {
  int id = 0;
  std::string depth;  // relative paths
  std::string laser;
  std::string depth_raw;  // optional 11-bit disparity PNG
  std::optional<RegionOfInterest> roi;
  std::optional<std::array<int, 2>> laser_beams;  // user's beam interval on the target
  std::optional<PoseGroundTruth> ground_truth;
};

struct Dataset {
  std::string folder;  // absolute or relative folder of the manifest
  std::string source;  // simulated / recorded / imported, free text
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
struct LaserScanRecord {
  std::vector<double> angles;
  std::vector<std::optional<double>> ranges;
  std::vector<std::optional<double>> intensities;
};
LaserScanRecord ReadLaserCsv(const std::string& path, const LaserGeometry& geometry);
std::string FormatLaserCsv(const LaserScanRecord& scan);

// 16-bit depth PNG (0 = invalid) as metres, row-major; throws InputError on a bad file.
struct DepthImage {
  int width = 0, height = 0;
  std::vector<std::uint16_t> values;
};
DepthImage ReadDepthPng(const std::string& path, const DepthIntrinsics& intrinsics);
void WritePng16(const std::string& path, int width, int height,
                const std::vector<std::uint16_t>& values);
void WritePng8(const std::string& path, int width, int height,
               const std::vector<std::uint8_t>& values);
std::vector<std::uint8_t> ReadPng8(const std::string& path, int width, int height);

}  // namespace lkcalib
