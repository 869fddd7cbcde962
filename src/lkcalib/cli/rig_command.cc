// `lkcalib rig --depth FILE --color FILE [--camera-from-depth FILE] [--depth-from-laser FILE]
// [--camera-from-laser FILE] [--out rig.yaml]`: the laser, the depth camera and a colour
// camera as one rig from the same board poses (pipeline/calibrate_rig.h).
#include <iostream>
#include <memory>

#include "lkcalib/cli/commands.h"
#include "lkcalib/pipeline/calibrate_rig.h"

namespace lkcalib {

CommandRunner AddRigCommand(CLI::App* app) {
  auto args = std::make_shared<RigRequest>();
  app->add_option("--depth", args->depth, "lkcalib-correspondences/1 of the depth camera (extract)")
      ->required();
  app->add_option("--color", args->color,
                  "lkcalib-correspondences/1 of the colour camera, same poses "
                  "(extract --camera color)")
      ->required();
  app->add_option("--depth-from-laser", args->depth_from_laser,
                  "A given depth_from_laser to test: YAML with depth_from_laser: {R, t}, or an "
                  "lkcalib-calibration/1 (its --method)");
  app->add_option("--camera-from-depth", args->camera_from_depth,
                  "A given camera_from_depth to test (e.g. the factory's): YAML with "
                  "camera_from_depth: {R, t}");
  app->add_option("--camera-from-laser", args->camera_from_laser,
                  "A given camera_from_laser to test: YAML with camera_from_laser: {R, t}, or "
                  "an lkcalib-calibration/1 with parent_frame: camera");
  app->add_option("--method", args->method, "The method of a given calibration file")
      ->capture_default_str();
  app->add_option("--significance", args->significance,
                  "A loop or a given link whose chi2 test has p below this does not agree")
      ->capture_default_str();
  app->add_option("--out", args->out, "Where to write lkcalib-rig/1");
  return [args] {
    CalibrateRig(*args, std::cout);
    return 0;
  };
}

}  // namespace lkcalib
