#include "lkcalib/pipeline/fuse_dataset.h"

#include <vector>

#include "lkcalib/common/error.h"
#include "lkcalib/common/format.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/calibration.h"
#include "lkcalib/io/dataset.h"
#include "lkcalib/io/png.h"
#include "lkcalib/io/pose_depth.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;

void CheckOptions(const FusionOptions& o) {
  if (!(o.max_height > o.min_height) || !(o.range_max > o.range_min) || !(o.range_min >= 0))
    throw InputError(
        "--min-height, --max-height, --range-min, --range-max: expected "
        "min_height < max_height and 0 <= range_min < range_max");
  if (!(o.floor_clearance >= 0 && o.floor_clearance < 2))
    throw InputError("--floor-clearance: expected 0-2 m, got " + RoundTrip(o.floor_clearance));
}

struct Frame {
  int id;
  DepthImage depth;
  LaserScanRecord laser;
  std::optional<std::vector<std::optional<double>>> truth;  // simulated scenarios
};

}  // namespace

FusionOptions FrameFusionOptions(const FusionOptions& base, bool ransac_floor,
                                 const DepthImage& depth, const DepthIntrinsics& intrinsics,
                                 const RigidTransform& depth_from_laser,
                                 const std::optional<DepthUnitCorrection>& unit,
                                 std::optional<FloorFit>* floor) {
  FusionOptions options = base;
  floor->reset();
  if (!ransac_floor) return options;
  *floor = FitFloorPlane(depth, intrinsics, depth_from_laser, FloorOptions(), unit);
  if (*floor) options.floor_in_laser = (*floor)->plane_in_laser;
  return options;
}

void WriteFusedPoseFiles(const fs::path& folder, const std::string& stem,
                         const FusedPoseOutputs& outputs) {
  fs::create_directories(folder / "fused");
  fs::create_directories(folder / "overlay");
  WriteFileAtomically((folder / "fused" / (stem + ".csv")).string(), outputs.csv);
  WriteFileAtomically((folder / "fused" / (stem + ".png")).string(),
                      EncodeRgbPng(outputs.map.width, outputs.map.height, outputs.map.rgb));
  WriteFileAtomically((folder / "overlay" / (stem + ".png")).string(),
                      EncodeRgbPng(outputs.overlay_picture.width, outputs.overlay_picture.height,
                                   outputs.overlay_picture.rgb));
}

int FuseDataset(const std::string& dataset_folder, const std::string& calibration_path,
                const std::string& method_name, const std::string& out,
                const FuseDatasetOptions& options, std::ostream& log, std::ostream& notes) {
  CheckOptions(options.fusion);
  std::error_code error;
  if (fs::exists(out, error) && !fs::is_empty(out, error))
    throw InputError(out + ": output folder: expected a new or empty folder");
  const Dataset dataset = ReadDataset(dataset_folder);
  if (!dataset.Find(StreamKind::kDepth) || !dataset.Find(StreamKind::kLaser))
    throw InputError(dataset_folder + "/dataset.yaml: expected a depth camera and a laser");
  const DepthIntrinsics intrinsics =
      options.depth_unit ? options.depth_unit->Intrinsics(dataset.Depth().depth.depth_scale)
                         : dataset.Depth().depth;
  const LaserGeometry& geometry = dataset.Laser().laser;
  const CalibrationFile file = ReadCalibration(calibration_path);
  file.RequireDepthFrame("fusing the depth camera into the scan");
  const CalibratedMethod& method = file.Method(method_name, "--method");
  std::optional<DepthUnitCorrection> unit;
  if (method.depth_correction && method.depth_correction_determined) {
    unit = DepthUnitCorrection{*method.depth_correction, method.baseline_focal};
  } else if (method.depth_correction) {
    notes << "note: " << calibration_path << ": " << method.name
          << "'s depth unit is undetermined; fusing without its correction\n";
  }
  // Read every pose first: bad input leaves nothing written.
  std::vector<Frame> frames;
  for (const DatasetPose& pose : dataset.poses) {
    const std::string depth_file = dataset.DepthFile(pose), laser_file = dataset.LaserFile(pose);
    if (depth_file.empty() || laser_file.empty()) continue;
    Frame frame{pose.id,
                ReadPoseDepth(dataset, pose, intrinsics,
                              options.depth_unit ? &*options.depth_unit : nullptr),
                ReadLaserCsv(dataset.Path(laser_file), geometry), std::nullopt};
    if (pose.ground_truth && !pose.ground_truth->obstacle_ranges.empty()) {
      frame.truth = ReadLaserCsv(dataset.Path(pose.ground_truth->obstacle_ranges), geometry).ranges;
    }
    frames.push_back(std::move(frame));
  }
  if (frames.empty())
    throw InputError(dataset_folder + "/dataset.yaml: poses: expected a pose with both devices");
  for (const Frame& frame : frames) {
    const std::string stem = PoseStem(frame.id);
    std::optional<FloorFit> floor;
    const FusionOptions frame_options =
        FrameFusionOptions(options.fusion, options.ransac_floor, frame.depth, intrinsics,
                           method.depth_from_laser, unit, &floor);
    if (floor) {
      log << "pose " << frame.id << ": floor " << Fixed(-floor->plane_in_laser.distance, 3)
          << " m below the laser, tilted " << Fixed(floor->tilt_deg, 2) << " deg, "
          << floor->num_inliers << " points\n";
    } else if (options.ransac_floor) {
      notes << "note: pose " << frame.id
            << ": no floor plane found below the laser; the height band alone\n";
    }
    const FusedPoseOutputs outputs = FusePose(
        frame.depth, intrinsics, method.depth_from_laser, geometry, frame.laser, frame_options,
        unit, frame.truth ? &*frame.truth : nullptr, "pose " + stem + ", " + method.name);
    WriteFusedPoseFiles(out, stem, outputs);
    log << "pose " << frame.id << ": " << outputs.from_laser << " beams from the laser, "
        << outputs.from_depth << " from depth; laser points off the depth surface: median "
        << Fixed(100.0 * outputs.overlay.median_m, 1) << " cm\n";
  }
  log << "wrote " << frames.size() << " fused scans to " << out << "/fused\n";
  return static_cast<int>(frames.size());
}

}  // namespace lkcalib
