// `lkcalib calibrate`: correspondences -> every requested solver -> Table-1-style table
// on stdout and, with --output, `lkcalib-calibration/1` (eval/calibration_report.h).
#include <iostream>
#include <memory>

#include "lkcalib/calib/registry.h"
#include "lkcalib/cli/commands.h"
#include "lkcalib/common/error.h"
#include "lkcalib/pipeline/calibrate_correspondences.h"

namespace lkcalib {

CommandRunner AddCalibrateCommand(CLI::App* app) {
  auto args = std::make_shared<CalibrateRequest>();
  auto threshold_m = std::make_shared<double>(0.0);
  app->add_option("--correspondences", args->correspondences,
                  "lkcalib-correspondences/1 file (planes + laser points per pose)")
      ->required();
  app->add_option(
         "--methods", args->methods,
         "'all' or a comma-separated list of " +
             [] {
               std::string names;
               for (const SolverSpec& s : SolverTable())
                 names += (names.empty() ? "" : ", ") + std::string(s.name);
               return names;
             }())
      ->capture_default_str();
  app->add_flag("--reject-poses", args->reject_poses,
                "Find and drop poses inconsistent with the rest (robust search over pose "
                "subsets)");
  auto* threshold = app->add_option("--threshold", *threshold_m,
                                    "Per-pose RMS orthogonal error (metres) above which a pose is "
                                    "rejected; automatic when not given");
  app->add_option("--seed", args->seed, "Seed for sampled pose subsets")->capture_default_str();
  app->add_option("--loss", args->loss,
                  "Robust loss on each laser point for t, rt and beam: none, huber:SCALE or "
                  "cauchy:SCALE (metres)")
      ->capture_default_str();
  app->add_option("--min-normal-spread", args->min_normal_spread_deg,
                  "Refuse poses whose plane normals spread less than this (degrees)")
      ->capture_default_str();
  app->add_flag("--ipopt-limited-memory", args->limited_memory_hessian,
                "rt-ipopt with a limited-memory Hessian instead of the exact one");
  app->add_option("--output", args->output,
                  "Where to write lkcalib-calibration/1 YAML; without it nothing is written");
  app->add_option("--ground-truth", args->ground_truth,
                  "YAML with the true depth_from_laser {R, t} (camera_from_laser for a colour "
                  "camera's planes): report errors");
  app->add_option("--unit-prior", args->unit_prior,
                  "rt-depth's prior on the depth unit: none, kinect (the measured spread of "
                  "Kinect v1 units) or unknown (a wider one)")
      ->capture_default_str();
  app->add_option("--depth-unit", args->depth_unit,
                  "The depth unit the planes' depth was made with (lkcalib-depth-unit/1 or the "
                  "Kinect toolbox's YAML), for --depth-unit-out");
  app->add_option("--depth-unit-out", args->depth_unit_out,
                  "Where to write that unit after rt-depth's correction (lkcalib-depth-unit/1): "
                  "the next import's or extract's --depth-unit");
  app->add_option("--prior", args->prior,
                  "lkcalib-prior/1 nominal transform with 1-sigmas: rt as the MAP estimate, for "
                  "poses that leave directions unobservable");
  return [args, threshold, threshold_m] {
    if (threshold->count() > 0) {
      if (!args->reject_poses) throw InputError("--threshold: only meaningful with --reject-poses");
      args->threshold = *threshold_m;
    }
    CalibrateCorrespondences(*args, std::cout, std::cerr);
    return 0;
  };
}

}  // namespace lkcalib
