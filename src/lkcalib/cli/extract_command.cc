// `lkcalib extract --dataset DIR --out correspondences.yaml`: RANSAC planes and laser
// lines of every pose (experiment/dataset_extraction.h), written as
// lkcalib-correspondences/1. The options carry the names of a config's `extraction:` map.
// `--depth-correction calib.yaml` applies the depth unit's error rt-depth found to every
// depth point first; the correspondences then name the corrected focal length.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "lkcalib/cli/commands.h"
#include "lkcalib/common/error.h"
#include "lkcalib/experiment/dataset_extraction.h"
#include "lkcalib/io/calibration.h"

namespace lkcalib {

CommandRunner AddExtractCommand(CLI::App* app) {
  struct Args {
    std::string dataset;
    std::string out;
    ExtractionOptions options;
    std::string depth_correction;
    std::string depth_correction_method = "rt-depth";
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
  app->add_option("--depth-correction", args->depth_correction,
                  "lkcalib-calibration/1 file whose method found the depth unit's error "
                  "(rt-depth): applied to every depth point before the plane fit");
  app->add_option("--depth-correction-method", args->depth_correction_method,
                  "The method of that file whose depth_correction to apply")
      ->capture_default_str();
  return [args] {
    const Dataset dataset = ReadDataset(args->dataset);
    if (!args->depth_correction.empty()) {
      const CalibrationFile calibration = ReadCalibration(args->depth_correction);
      const CalibratedMethod& method =
          calibration.Method(args->depth_correction_method, "--depth-correction-method");
      if (!method.depth_correction) {
        throw InputError(args->depth_correction + ": methods." + method.name +
                         ".depth_correction: missing (only methods that estimate the depth "
                         "unit, rt-depth, write one)");
      }
      if (!method.depth_correction_determined) {
        throw InputError(args->depth_correction + ": methods." + method.name +
                         ".depth_correction.determined: false: the capture did not determine "
                         "the unit better than the spread of real units; recapture (more "
                         "distances and tilts) rather than apply it");
      }
      // The correction is relative to the nominal constants it was estimated with.
      const double dataset_bf = dataset.depth_camera.baseline * dataset.depth_camera.fx;
      if (!(std::abs(method.baseline_focal - dataset_bf) <= 1e-6 * dataset_bf)) {
        std::ostringstream message;
        message << args->depth_correction << ": methods." << method.name
                << ".depth_correction.baseline_focal: " << method.baseline_focal << " m px, but "
                << args->dataset << " has depth_camera baseline x fx = " << dataset_bf
                << ": the correction belongs to other nominal constants";
        throw InputError(message.str());
      }
      args->options.depth_correction = method.depth_correction;
      args->options.depth_correction_baseline_focal = method.baseline_focal;
      std::cout << "depth correction from " << args->depth_correction << " (" << method.name
                << "): scale " << method.depth_correction->scale << ", disparity offset "
                << method.depth_correction->disparity_offset_px << " px\n";
    }
    std::string error;
    if (!args->options.Check(&error)) throw InputError("extraction options: " + error);
    const ExtractionResult result = ExtractDataset(dataset, args->options);
    for (const PoseExtraction& pose : result.poses) {
      std::cout << "pose " << std::setw(3) << pose.id << ": ";
      if (!pose.ok) {
        std::cout << "skipped: " << pose.problem << "\n";
        continue;
      }
      std::cout << std::fixed << std::setprecision(3) << "plane d "
                << pose.plane.plane_in_depth.distance << " m, inliers " << std::setprecision(2)
                << 100 * pose.plane.inlier_ratio << " %, rms " << std::setprecision(1)
                << 1000 * pose.plane.rms << " mm; laser beams " << pose.line.beams[0] << "-"
                << pose.line.beams[1] << ", " << pose.line.points.size() << " points, line rms "
                << 1000 * pose.line.rms << " mm\n";
    }
    if (result.correspondences.poses.empty()) {
      throw InputError(args->dataset + ": poses: no pose gave both a plane and a laser line");
    }
    WriteCorrespondences(args->out, result.correspondences);
    std::cout << "wrote " << args->out << " (" << result.correspondences.poses.size() << " of "
              << result.poses.size() << " poses)\n";
    return 0;
  };
}

}  // namespace lkcalib
