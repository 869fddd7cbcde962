// `lkcalib extract --dataset DIR --out correspondences.yaml`: RANSAC planes and laser
// lines of every pose (extraction/extract.h), written as lkcalib-correspondences/1.
#include <iomanip>
#include <iostream>
#include <memory>

#include "lkcalib/cli/commands.h"
#include "lkcalib/common/error.h"
#include "lkcalib/extraction/extract.h"

namespace lkcalib {

CommandRunner AddExtractCommand(CLI::App* app) {
  struct Args {
    std::string dataset;
    std::string out;
    ExtractionOptions options;
  };
  auto args = std::make_shared<Args>();
  app->add_option("--dataset", args->dataset, "Dataset folder (with dataset.yaml)")->required();
  app->add_option("--out", args->out, "Correspondence file to write")->required();
  app->add_option("--plane-threshold", args->options.plane.distance_threshold,
                  "RANSAC plane inlier distance (m)")
      ->capture_default_str();
  app->add_option("--ransac-iterations", args->options.plane.max_iterations,
                  "RANSAC iterations (plane)")
      ->capture_default_str();
  app->add_option("--line-threshold", args->options.line.ransac_threshold,
                  "Laser line RANSAC inlier distance (m)")
      ->capture_default_str();
  app->add_flag("--ground-truth-beams", args->options.use_ground_truth_beams,
                "Simulated data: take the target's beams from the ground truth");
  app->add_flag(
      "--raw-laser-points", [args](std::int64_t) { args->options.line.project_onto_line = false; },
      "Keep the raw laser points instead of projecting them onto the fitted line");
  return [args] {
    std::string error;
    if (!args->options.plane.Check(&error) || !args->options.line.Check(&error))
      throw InputError(error);
    const Dataset dataset = ReadDataset(args->dataset);
    const ExtractionResult result = ExtractCorrespondences(dataset, args->options);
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
