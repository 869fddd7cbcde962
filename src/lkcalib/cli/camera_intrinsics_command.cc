// `lkcalib camera-intrinsics --dataset DIR [--target FILE] [--model pinhole|fisheye] --out
// cam.yaml`: the colour camera's intrinsics from its views of the board
// (pipeline/camera_intrinsics.h), as camera_info YAML.
#include <iostream>
#include <memory>

#include "lkcalib/cli/commands.h"
#include "lkcalib/pipeline/camera_intrinsics.h"

namespace lkcalib {

CommandRunner AddCameraIntrinsicsCommand(CLI::App* app) {
  auto args = std::make_shared<CameraIntrinsicsRequest>();
  app->add_option("--dataset", args->dataset, "Dataset folder with a colour stream")->required();
  app->add_option("--target", args->target,
                  "The board (lkcalib-target/1); default DATASET/target.yaml");
  app->add_option("--model", args->model,
                  "pinhole (Brown-Conrady, plumb_bob) or fisheye (equidistant)")
      ->check(CLI::IsMember({"pinhole", "fisheye"}))
      ->capture_default_str();
  app->add_option("--camera-name", args->camera_name, "camera_name in the file")
      ->capture_default_str();
  app->add_option("--corner-window", args->corner_window_px,
                  "Chessboard corners refined in this fixed half-window, px (default 0: half "
                  "the corner spacing, which a small board needs)")
      ->check(CLI::Range(0, 50));
  app->add_option("--out", args->out, "camera_info YAML to write")->required();
  return [args] {
    CalibrateDatasetIntrinsics(*args, std::cout);
    return 0;
  };
}

}  // namespace lkcalib
