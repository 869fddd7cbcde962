// The dataset format `lkcalib-dataset/2` (datasets/README.md, docs/design.md): one folder
// with a manifest `dataset.yaml` naming its sensors' streams, each of a kind (depth,
// laser, colour), and per pose a file of each stream that has one; for simulated data the
// ground truth. `lkcalib-dataset/1` manifests (fixed depth and laser fields) still read,
// as the streams "depth" and "laser". The same reader serves simulated, recorded and
// imported data; every problem is an InputError naming the file and the field.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lkcalib/geometry/plane.h"
#include "lkcalib/geometry/rigid_transform.h"
#include "lkcalib/io/dataset_files.h"
#include "lkcalib/sensor/depth_image.h"
#include "lkcalib/sensor/laser_scan.h"
#include "lkcalib/sensor/pinhole_camera.h"

namespace lkcalib {

inline constexpr char kDatasetFormat[] = "lkcalib-dataset/2";
inline constexpr char kDatasetFormatV1[] = "lkcalib-dataset/1";

// What a stream holds a frame of, a pose at a time.
enum class StreamKind {
  kDepth,  // 16-bit depth PNG (value x depth_scale = m), optionally the raw disparity beside
  kLaser,  // a laser scan CSV
  kColor,  // an 8-bit grey or colour image
};
const char* ToString(StreamKind kind);  // "depth", "laser", "color"

// One sensor's stream: its name (unique in the dataset, also its frame's name in the
// ground truth), its kind, and the geometry of its frames (the member of its kind).
struct DatasetStream {
  std::string name;
  StreamKind kind = StreamKind::kDepth;
  DepthIntrinsics depth;  // kDepth
  LaserGeometry laser;    // kLaser
  PinholeCamera camera;   // kColor
  // kDepth: the relative path of the depth unit (lkcalib-depth-unit/1) its depth values were
  // converted from its raw files with; empty when not stated.
  std::string depth_unit;
  // kColor: false when the manifest gives only the image size (an import without
  // intrinsics): `camera-intrinsics` finds them, `extract --camera color` asks for them.
  bool intrinsics_known = true;
};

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
  // Per stream name, the relative path of this pose's frame; a pose need not have a frame
  // of every stream (a recording with one device), never of none.
  std::map<std::string, std::string> files;
  // Optional, per stream: a depth stream's raw 11-bit disparity PNG beside the depth; a
  // laser stream's every scan of the pose (its file the per-beam median), io/dataset_files.h.
  std::map<std::string, std::string> raw;
  // The Kinect's accelerometer when the pose was taken (m/s^2, libfreenect's axes,
  // freenect_get_mks_accel): the gravity's direction, up to the sign of each axis.
  std::optional<std::array<double, 3>> accelerometer;
  std::optional<RegionOfInterest> roi;            // in the depth stream's image
  std::optional<std::array<int, 2>> laser_beams;  // user's beam interval on the target
  std::optional<PoseGroundTruth> ground_truth;

  // The target's beams to extract on: the user's interval, else with `use_ground_truth` a
  // simulated pose's true one; empty: search the scan for it.
  std::optional<std::array<int, 2>> TargetBeams(bool use_ground_truth) const {
    if (laser_beams || !use_ground_truth || !ground_truth) return laser_beams;
    return ground_truth->laser_beams;
  }
  // The file of `stream` in this pose, "" when it has none.
  std::string File(const std::string& stream) const;
  bool Has(const std::string& stream) const { return !File(stream).empty(); }
};

struct Dataset {
  std::string folder;  // absolute or relative folder of the manifest
  std::string source;  // simulated / recorded / imported, free text
  // In manifest order. At most one stream of each kind: the calibration pairs the depth
  // (or colour) camera with the laser; a dataset of one device has only its stream.
  std::vector<DatasetStream> streams;
  std::optional<RigidTransform> depth_from_laser;  // ground truth, simulated data only
  // Ground truth of a simulated colour camera: its pose against the depth camera (the
  // manifest also states camera_from_laser, their composition).
  std::optional<RigidTransform> camera_from_depth;
  std::optional<RigidTransform> CameraFromLaser() const;
  // The calibration target's outer width and height (m), `target_size: [w, h]`: what
  // extract's search for the target without an ROI compares a planar segment's size with
  // (extraction/target_search.h). Optional; the simulator writes it.
  std::optional<std::array<double, 2>> target_size;
  std::vector<DatasetPose> poses;

  std::string Path(const std::string& relative) const;
  // The stream of that kind; null when there is none.
  const DatasetStream* Find(StreamKind kind) const;
  // The depth stream, the laser stream: InputError naming the manifest when there is none.
  const DatasetStream& Depth() const;
  const DatasetStream& Laser() const;
  // Adds a stream (its name must be new, its kind not yet there).
  DatasetStream& AddStream(const std::string& name, StreamKind kind);
  // The file of the depth or laser stream in `pose`, "" when the dataset or the pose has
  // none.
  std::string DepthFile(const DatasetPose& pose) const;
  std::string LaserFile(const DatasetPose& pose) const;
};

Dataset ReadDataset(const std::string& folder);
std::string FormatManifest(const Dataset& dataset);
void WriteManifest(const Dataset& dataset);

}  // namespace lkcalib
