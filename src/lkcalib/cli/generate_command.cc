// `lkcalib generate`: synthetic plane-line correspondences with known ground truth, the
// example data of datasets/examples/ (calib/synthetic_correspondences.h).
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "lkcalib/cli/commands.h"
#include "lkcalib/common/error.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/correspondences.h"
#include "lkcalib/io/geometry_yaml.h"
#include "lkcalib/synthetic/synthetic_correspondences.h"

namespace lkcalib {
namespace {

struct GenerateArgs {
  SyntheticOptions options;
  std::string output;
  std::string ground_truth_output;
};

std::string GroundTruthYaml(const SyntheticScene& scene, const SyntheticOptions& options) {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  out << "# ground truth of the synthetic correspondences (lkcalib generate)\n";
  out << "convention: p_depth = R * p_laser + t\n";
  out << "depth_from_laser: " << FormatTransform(scene.depth_from_laser) << "\n";
  out << "noise: {range: " << options.range_noise << ", normal_deg: " << options.normal_noise_deg
      << ", distance: " << options.distance_noise << "}\n";
  out << "bad_poses: [";
  for (int j = options.num_poses - options.num_bad_poses; j < options.num_poses; ++j) {
    out << (j > options.num_poses - options.num_bad_poses ? ", " : "") << j;
  }
  out << "]\nseed: " << options.seed << "\n";
  return out.str();
}

int RunGenerate(const GenerateArgs& args) {
  const SyntheticOptions& o = args.options;
  if (o.num_poses < 1 || o.points_per_pose < 2 || o.num_bad_poses < 0 ||
      o.num_bad_poses > o.num_poses || !(o.min_distance > 0) ||
      !(o.max_distance >= o.min_distance) || !(o.range_noise >= 0) || !(o.normal_noise_deg >= 0) ||
      !(o.distance_noise >= 0) || !(o.max_tilt_deg >= 0 && o.max_tilt_deg < 60)) {
    throw InputError(
        "generate: expected --poses >= 1, --points >= 2, 0 <= --bad-poses <= --poses, "
        "0 < --min-distance <= --max-distance, non-negative noise, --max-tilt in [0, 60)");
  }
  const SyntheticScene scene = GenerateSyntheticCorrespondences(o);
  CorrespondenceSet set;
  set.poses = scene.observations;
  WriteCorrespondences(args.output, set);
  if (!args.ground_truth_output.empty()) {
    WriteFileAtomically(args.ground_truth_output, GroundTruthYaml(scene, o));
  }
  std::cout << "wrote " << args.output << " (" << o.num_poses << " poses x " << o.points_per_pose
            << " points)\n";
  return 0;
}

}  // namespace

CommandRunner AddGenerateCommand(CLI::App* app) {
  auto args = std::make_shared<GenerateArgs>();
  SyntheticOptions& o = args->options;
  app->add_option("--poses", o.num_poses, "Number of target poses")->capture_default_str();
  app->add_option("--points", o.points_per_pose, "Laser points per pose")->capture_default_str();
  app->add_option("--range-noise", o.range_noise, "Laser range sigma (m)")->capture_default_str();
  app->add_option("--normal-noise", o.normal_noise_deg, "Plane normal sigma (degrees)")
      ->capture_default_str();
  app->add_option("--distance-noise", o.distance_noise, "Plane distance sigma (m)")
      ->capture_default_str();
  app->add_option("--min-distance", o.min_distance, "Nearest target (m)")->capture_default_str();
  app->add_option("--max-distance", o.max_distance, "Farthest target (m)")->capture_default_str();
  app->add_option("--max-tilt", o.max_tilt_deg, "Largest target tilt (degrees)")
      ->capture_default_str();
  app->add_option("--bad-poses", o.num_bad_poses,
                  "Move the plane of this many last poses (simulated bad poses)")
      ->capture_default_str();
  app->add_option("--bad-pose-offset", o.bad_pose_offset, "How far a bad pose's plane moved (m)")
      ->capture_default_str();
  app->add_option("--bad-pose-rotation", o.bad_pose_rotation_deg,
                  "How far a bad pose's plane turned (degrees)")
      ->capture_default_str();
  app->add_option("--seed", o.seed, "Random seed")->capture_default_str();
  app->add_option("--output", args->output, "Correspondence file to write")->required();
  app->add_option("--ground-truth", args->ground_truth_output,
                  "Also write the ground-truth depth_from_laser here");
  return [args] { return RunGenerate(*args); };
}

}  // namespace lkcalib
