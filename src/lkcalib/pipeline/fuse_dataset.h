// Fusing a dataset (`lkcalib fuse`, the paper's Section 4): every pose with both devices
// fused by a calibration's method into OUT/fused/NNN.csv (index, angle, range, source),
// OUT/fused/NNN.png (the top-down map) and OUT/overlay/NNN.png (the laser in the depth
// image). The per-pose composition (the floor plane when asked, the fused scan, its three
// files) is the one the fusion experiment uses too (experiment/fusion_experiment.h).
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "lkcalib/extraction/floor_plane.h"
#include "lkcalib/fusion/fused_pose.h"
#include "lkcalib/geometry/depth_correction.h"
#include "lkcalib/geometry/rigid_transform.h"
#include "lkcalib/sensor/depth_image.h"
#include "lkcalib/sensor/depth_unit.h"

namespace lkcalib {

// `base` with the floor plane of this frame when `ransac_floor` (extraction/floor_plane.h);
// `floor` gets the fit (nullopt when none was found or not asked for).
FusionOptions FrameFusionOptions(const FusionOptions& base, bool ransac_floor,
                                 const DepthImage& depth, const DepthIntrinsics& intrinsics,
                                 const RigidTransform& depth_from_laser,
                                 const std::optional<DepthUnitCorrection>& unit,
                                 std::optional<FloorFit>* floor);

// fused/STEM.csv, fused/STEM.png and overlay/STEM.png under `folder` (created), atomically.
void WriteFusedPoseFiles(const std::filesystem::path& folder, const std::string& stem,
                         const FusedPoseOutputs& outputs);

struct FuseDatasetOptions {
  FusionOptions fusion;
  bool ransac_floor = false;  // --floor ransac: also drop the floor by its own plane
  // `fuse --depth-unit`: every pose's raw disparity converted through this unit instead of
  // its stored depth (io/pose_depth.h), back-projected with the unit's intrinsics.
  std::optional<DepthUnit> depth_unit;
};

// Checks the options, the calibration (depth_from_laser, the method; rt-depth's unit
// correction applied when determined) and every pose before writing anything into `out`
// (new or empty); progress on `log`, notes on `notes`. Returns the number of fused scans.
int FuseDataset(const std::string& dataset_folder, const std::string& calibration_path,
                const std::string& method_name, const std::string& out,
                const FuseDatasetOptions& options, std::ostream& log, std::ostream& notes);

}  // namespace lkcalib
