// `lkcalib rig --depth FILE --color FILE [--camera-from-depth FILE] [--depth-from-laser FILE]
// [--camera-from-laser FILE] [--out rig.yaml]`: the laser, the depth camera and a colour
// camera as one rig from the same board poses (pipeline/calibrate_rig.h). On planes only (no
// laser): `[--depth-unit F] [--depth-unit-out F] [--unit none|rt-depth|free]`, camera_from_depth
// and the depth unit (pipeline/calibrate_planes_rig.h).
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
                  "camera_from_depth: {R, t}, or the Kinect toolbox's YAML (dR, dt, err_*)");
  app->add_option("--camera-from-laser", args->camera_from_laser,
                  "A given camera_from_laser to test: YAML with camera_from_laser: {R, t}, or "
                  "an lkcalib-calibration/1 with parent_frame: camera");
  app->add_option("--method", args->method, "The method of a given calibration file")
      ->capture_default_str();
  app->add_option("--significance", args->significance,
                  "A loop or a given link whose chi2 test has p below this does not agree")
      ->capture_default_str();
  app->add_option("--out", args->out, "Where to write lkcalib-rig/1");
  app->add_option("--depth-unit", args->depth_unit,
                  "Planes only: the depth unit the depth planes were made with (lkcalib-depth-"
                  "unit/1 or the Kinect toolbox's YAML)");
  app->add_option("--depth-unit-out", args->depth_unit_out,
                  "Planes only: where to write that unit corrected (lkcalib-depth-unit/1)");
  app->add_option("--unit", args->unit_model,
                  "Planes only: the unit's parameters estimated with camera_from_depth: none, "
                  "rt-depth (focal scale and disparity offset) or free (focal scale, disparity "
                  "scale and offset)")
      ->capture_default_str();
  return [args] {
    CalibrateRig(*args, std::cout);
    return 0;
  };
}

}  // namespace lkcalib
