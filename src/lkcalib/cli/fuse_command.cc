// `lkcalib fuse --dataset DIR --calibration FILE [--method rt] --out DIR`
// (pipeline/fuse_dataset.h): every pose with both devices fused (fusion/fuse_scan.h) into
// OUT/fused/NNN.csv, one row a laser beam: index, angle (rad), range (m; inf when neither sensor
// has a return) and source (laser, depth, or empty); OUT/fused/NNN.png, the top-down map, and
// OUT/overlay/NNN.png, the laser in the depth image (fusion/fusion_figures.h). rt-depth's unit
// correction is applied when the method has one that is determined.
#include <iostream>
#include <memory>

#include "lkcalib/cli/commands.h"
#include "lkcalib/io/depth_unit_file.h"
#include "lkcalib/pipeline/fuse_dataset.h"

namespace lkcalib {

CommandRunner AddFuseCommand(CLI::App* app) {
  struct Args {
    std::string dataset, calibration, method = "rt", out, floor = "band", depth_unit;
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
  app->add_option("--depth-unit", args->depth_unit,
                  "Depth unit (lkcalib-depth-unit/1 or the Kinect toolbox's YAML): every pose's "
                  "raw disparity converted with it instead of the stored depth");
  return [args] {
    FuseDatasetOptions options;
    options.fusion = args->options;
    options.ransac_floor = args->floor == "ransac";
    if (!args->depth_unit.empty()) options.depth_unit = ReadDepthUnit(args->depth_unit);
    FuseDataset(args->dataset, args->calibration, args->method, args->out, options, std::cout,
                std::cerr);
    return 0;
  };
}

}  // namespace lkcalib
