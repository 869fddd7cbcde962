// `lkcalib fuse --dataset DIR --calibration FILE [--method rt] --out DIR`: every pose with
// both devices fused (fusion/fuse_scan.h) into OUT/fused/NNN.csv, one row a laser beam:
// index, angle (rad), range (m; inf when neither sensor has a return) and source
// (laser, depth, or empty); OUT/fused/NNN.png, the top-down map, and OUT/overlay/NNN.png,
// the laser in the depth image (fusion/fusion_figures.h). rt-depth's unit correction is
// applied when the method has one that is determined.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "lkcalib/cli/commands.h"
#include "lkcalib/common/error.h"
#include "lkcalib/common/format.h"
#include "lkcalib/extraction/floor_plane.h"
#include "lkcalib/fusion/fused_pose.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/calibration.h"
#include "lkcalib/io/dataset.h"
#include "lkcalib/io/png.h"

namespace lkcalib {

CommandRunner AddFuseCommand(CLI::App* app) {
  struct Args {
    std::string dataset, calibration, method = "rt", out, floor = "band";
    FusionOptions options;
  };
  auto args = std::make_shared<Args>();
  app->add_option("--dataset", args->dataset, "Dataset folder (with dataset.yaml)")->required();
  app->add_option("--calibration", args->calibration, "lkcalib-calibration/1 file")->required();
  app->add_option("--method", args->method, "Which method of the file")->capture_default_str();
  app->add_option("--out", args->out,
                  "Folder to write fused/NNN.csv, fused/NNN.png, overlay/NNN.png in (new or empty)")
      ->required();
  app->add_option("--min-height", args->options.min_height,
                  "Lowest depth point kept, m above the scan plane (laser z up); a few cm "
                  "above the floor")
      ->capture_default_str();
  app->add_option("--max-height", args->options.max_height,
                  "Highest depth point kept, m (the robot's height)")
      ->capture_default_str();
  app->add_option("--range-min", args->options.range_min, "m, in the scan plane")
      ->capture_default_str();
  app->add_option("--range-max", args->options.range_max, "m, in the scan plane")
      ->capture_default_str();
  app->add_option("--floor", args->floor,
                  "band: the floor is dropped by --min-height only; ransac: also by its own "
                  "plane, found by RANSAC in each frame (for a laser not parallel to the floor)")
      ->check(CLI::IsMember({"band", "ransac"}))
      ->capture_default_str();
  app->add_option("--floor-clearance", args->options.floor_clearance,
                  "With --floor ransac: points less than this above the floor plane are dropped, m")
      ->capture_default_str();
  return [args] {
    const FusionOptions& o = args->options;
    if (!(o.max_height > o.min_height) || !(o.range_max > o.range_min) || !(o.range_min >= 0))
      throw InputError(
          "--min-height, --max-height, --range-min, --range-max: expected "
          "min_height < max_height and 0 <= range_min < range_max");
    if (!(o.floor_clearance >= 0 && o.floor_clearance < 2))
      throw InputError("--floor-clearance: expected 0-2 m, got " + RoundTrip(o.floor_clearance));
    std::error_code error;
    if (std::filesystem::exists(args->out, error) && !std::filesystem::is_empty(args->out, error))
      throw InputError(args->out + ": output folder: expected a new or empty folder");
    const Dataset dataset = ReadDataset(args->dataset);
    if (!dataset.has_depth_camera || !dataset.has_laser)
      throw InputError(args->dataset + "/dataset.yaml: expected a depth camera and a laser");
    const CalibrationFile file = ReadCalibration(args->calibration);
    const CalibratedMethod& method = file.Method(args->method, "--method");
    std::optional<DepthUnitCorrection> unit;
    if (method.depth_correction && method.depth_correction_determined) {
      unit = DepthUnitCorrection{*method.depth_correction, method.baseline_focal};
    } else if (method.depth_correction) {
      std::cerr << "note: " << args->calibration << ": " << method.name
                << "'s depth unit is undetermined; fusing without its correction\n";
    }
    // Read every pose first: bad input leaves nothing written.
    struct Frame {
      int id;
      DepthImage depth;
      LaserScanRecord laser;
      std::optional<std::vector<std::optional<double>>> truth;  // simulated scenarios
    };
    std::vector<Frame> frames;
    for (const DatasetPose& pose : dataset.poses) {
      if (pose.depth.empty() || pose.laser.empty()) continue;
      Frame frame{pose.id, ReadDepthPng(dataset.Path(pose.depth), dataset.depth_camera),
                  ReadLaserCsv(dataset.Path(pose.laser), dataset.laser), std::nullopt};
      if (pose.ground_truth && !pose.ground_truth->obstacle_ranges.empty()) {
        frame.truth =
            ReadLaserCsv(dataset.Path(pose.ground_truth->obstacle_ranges), dataset.laser).ranges;
      }
      frames.push_back(std::move(frame));
    }
    if (frames.empty())
      throw InputError(args->dataset + "/dataset.yaml: poses: expected a pose with both devices");
    const std::filesystem::path out(args->out);
    std::filesystem::create_directories(out / "fused");
    std::filesystem::create_directories(out / "overlay");
    for (const Frame& frame : frames) {
      const std::string stem = PoseStem(frame.id);
      FusionOptions frame_options = o;
      if (args->floor == "ransac") {
        const std::optional<FloorFit> floor = FitFloorPlane(
            frame.depth, dataset.depth_camera, method.depth_from_laser, FloorOptions(), unit);
        if (floor) {
          frame_options.floor_in_laser = floor->plane_in_laser;
          std::cout << "pose " << frame.id << ": floor "
                    << Fixed(-floor->plane_in_laser.distance, 3) << " m below the laser, tilted "
                    << Fixed(floor->tilt_deg, 2) << " deg, " << floor->num_inliers << " points\n";
        } else {
          std::cerr << "note: pose " << frame.id
                    << ": no floor plane found below the laser; the height band alone\n";
        }
      }
      const FusedPoseOutputs outputs =
          FusePose(frame.depth, dataset.depth_camera, method.depth_from_laser, dataset.laser,
                   frame.laser, frame_options, unit, frame.truth ? &*frame.truth : nullptr,
                   "pose " + stem + ", " + method.name);
      WriteFileAtomically((out / "fused" / (stem + ".csv")).string(), outputs.csv);
      WriteFileAtomically((out / "fused" / (stem + ".png")).string(),
                          EncodeRgbPng(outputs.map.width, outputs.map.height, outputs.map.rgb));
      WriteFileAtomically(
          (out / "overlay" / (stem + ".png")).string(),
          EncodeRgbPng(outputs.overlay_picture.width, outputs.overlay_picture.height,
                       outputs.overlay_picture.rgb));
      std::cout << "pose " << frame.id << ": " << outputs.from_laser << " beams from the laser, "
                << outputs.from_depth << " from depth; laser points off the depth surface: median "
                << Fixed(100.0 * outputs.overlay.median_m, 1) << " cm\n";
    }
    std::cout << "wrote " << frames.size() << " fused scans to " << args->out << "/fused\n";
    return 0;
  };
}

}  // namespace lkcalib
