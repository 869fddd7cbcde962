// `lkcalib plan [--correspondences FILE] [--rig calibration.yaml] [--poses K] [--count N]`:
// where to hold the board next; the flags into PlanCaptureOptions (pipeline/plan_capture.h).
#include <iostream>
#include <memory>
#include <vector>

#include "lkcalib/cli/commands.h"
#include "lkcalib/pipeline/plan_capture.h"

namespace lkcalib {

CommandRunner AddPlanCommand(CLI::App* app) {
  // The flags straight into the stage's options; the two pairs through vectors (CLI11's
  // expected(2)).
  auto args = std::make_shared<PlanCaptureOptions>();
  auto board = std::make_shared<std::vector<double>>(std::vector<double>{0.8, 0.8});
  auto image = std::make_shared<std::vector<int>>(std::vector<int>{640, 480});
  app->add_option("--correspondences", args->correspondences,
                  "lkcalib-correspondences/1: the poses taken so far (extract)");
  app->add_option("--rig", args->rig,
                  "lkcalib-calibration/1 whose --method is the current estimate; default rt on "
                  "the poses (5 or more), else the sensors facing the same way");
  app->add_option("--method", args->method, "The method of the --rig file")->capture_default_str();
  app->add_option("--poses", args->poses,
                  "Use only the first K poses of the correspondences (0: plan a whole capture)");
  app->add_option("--count", args->count,
                  "Poses to suggest (with --poses 0: at most this many, 20 by default)");
  app->add_option("--target-sigma-mm", args->target_sigma_mm,
                  "Stop once the translation 1-sigma (sqrt of the trace) reaches this, mm")
      ->capture_default_str();
  app->add_option("--model", args->model,
                  "rt: the extrinsic's information; rt-depth: the extrinsic's and the depth "
                  "unit's (focal scale, disparity offset), for a capture that is to determine "
                  "the unit too")
      ->check(CLI::IsMember({"rt", "rt-depth"}))
      ->capture_default_str();
  app->add_option("--board", *board, "The board's width and height, m")
      ->expected(2)
      ->capture_default_str();
  app->add_option("--image", *image, "The depth image's width and height, px")
      ->expected(2)
      ->capture_default_str();
  return [args, board, image] {
    PlanCaptureOptions options = *args;
    options.board = {(*board)[0], (*board)[1]};
    options.image = {(*image)[0], (*image)[1]};
    PlanCapture(options, std::cout);
    return 0;
  };
}

}  // namespace lkcalib
