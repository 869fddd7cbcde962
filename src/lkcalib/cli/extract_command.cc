// `lkcalib extract --dataset DIR --out correspondences.yaml`: RANSAC planes and laser
// lines of every pose (pipeline/extract_dataset.h), written as
// lkcalib-correspondences/1. The options carry the names of a config's `extraction:` map.
// `--depth-correction calib.yaml` applies the depth unit's error rt-depth found to every
// depth point first; the correspondences then name the corrected focal length.
// `--depth-unit unit.yaml` converts every pose's raw disparity through that depth unit
// (io/depth_unit_file.h) instead of reading the stored depth. A dataset without a laser gives
// planes-only correspondences.
#include <iostream>
#include <memory>

#include "lkcalib/cli/commands.h"
#include "lkcalib/common/error.h"
#include "lkcalib/io/depth_unit_file.h"
#include "lkcalib/pipeline/extract_color.h"
#include "lkcalib/pipeline/extract_dataset.h"

namespace lkcalib {

CommandRunner AddExtractCommand(CLI::App* app) {
  struct Args {
    std::string dataset;
    std::string out;
    ExtractionOptions options;
    std::string depth_correction;
    std::string depth_correction_method = "rt-depth";
    std::string depth_unit;
    bool no_disparity_map = false;
    std::string camera = "depth";
    std::string target, intrinsics;
    double max_rms_px = 1.0;
    std::vector<double> target_size;
  };
  auto args = std::make_shared<Args>();
  ExtractionOptions& o = args->options;
  app->add_option("--dataset", args->dataset, "Dataset folder (with dataset.yaml)")->required();
  app->add_option("--out", args->out, "Correspondence file to write")->required();
  app->add_option("--plane-threshold", o.plane.distance_threshold,
                  "RANSAC plane inlier distance (m)")
      ->capture_default_str();
  app->add_option("--ransac-iterations", o.plane.max_iterations, "RANSAC iterations (plane)")
      ->capture_default_str();
  app->add_option("--ransac-sample-points", o.plane.ransac_sample_points,
                  "Points RANSAC scores its hypotheses on (0 = all; default 5000)");
  app->add_option("--laser-line-threshold", o.line.ransac_threshold,
                  "Laser line RANSAC inlier distance (m)")
      ->capture_default_str();
  app->add_option("--project-onto-line", o.line.project_onto_line,
                  "Project the laser points onto their fitted line (the paper's correction)")
      ->capture_default_str();
  app->add_flag("--use-ground-truth-beams", o.use_ground_truth_beams,
                "Simulated data: take the target's beams from the ground truth");
  app->add_option("--laser-line-seed", o.line.seed, "Seed of the laser line RANSAC")
      ->capture_default_str();
  app->add_option("--target-size", args->target_size,
                  "The target's width and height (m) that a pose without an ROI is searched "
                  "for; default the dataset's target_size")
      ->expected(2);
  app->add_option("--depth-correction", args->depth_correction,
                  "lkcalib-calibration/1 file whose method found the depth unit's error "
                  "(rt-depth): applied to every depth point before the plane fit");
  app->add_option("--depth-correction-method", args->depth_correction_method,
                  "The method of that file whose depth_correction to apply")
      ->capture_default_str();
  app->add_option("--depth-unit", args->depth_unit,
                  "Depth unit (lkcalib-depth-unit/1 or the Kinect toolbox's YAML): every pose's "
                  "raw disparity converted with it instead of the stored depth");
  app->add_flag("--planes-only", o.planes_only,
                "Leave the dataset's laser out: every pose's depth plane alone, with its "
                "covariance (for lkcalib rig without a laser)");
  app->add_flag("--no-disparity-map", args->no_disparity_map,
                "With --depth-unit: leave out the unit's per-pixel disparity distortion map "
                "(d_k = d), to see what it corrects");
  app->add_option("--camera", args->camera,
                  "Which camera's planes: depth (RANSAC on the depth image) or color (the "
                  "board's pose in the colour image)")
      ->check(CLI::IsMember({"depth", "color"}))
      ->capture_default_str();
  app->add_option("--target", args->target,
                  "--camera color: the board (lkcalib-target/1); default DATASET/target.yaml");
  app->add_option("--intrinsics", args->intrinsics,
                  "--camera color: camera_info YAML (or the Kinect toolbox's YAML: its rK1, rkc1), "
                  "instead of the dataset's intrinsics");
  app->add_option("--max-board-rms", args->max_rms_px,
                  "--camera color: largest board reprojection rms trusted, px")
      ->capture_default_str();
  return [args] {
    if (!args->target_size.empty())
      args->options.target_size = std::array<double, 2>{args->target_size[0], args->target_size[1]};
    if (args->camera == "color") {
      ColorExtractionOptions color;
      color.line = args->options.line;
      color.use_ground_truth_beams = args->options.use_ground_truth_beams;
      color.max_rms_px = args->max_rms_px;
      color.planes_only = args->options.planes_only;
      ExtractColorDatasetToFile(args->dataset, args->out, args->target, args->intrinsics, color,
                                std::cout);
      return 0;
    }
    if (args->no_disparity_map && args->depth_unit.empty())
      throw InputError(
          "--no-disparity-map: expected --depth-unit, the unit whose map to leave out");
    if (!args->depth_unit.empty()) {
      args->options.depth_unit = ReadDepthUnit(args->depth_unit);
      if (args->no_disparity_map) args->options.depth_unit->distortion.reset();
    }
    ExtractDatasetToFile(args->dataset, args->out, args->options, args->depth_correction,
                         args->depth_correction_method, std::cout);
    return 0;
  };
}

}  // namespace lkcalib
