// `lkcalib overlay --dataset DIR --calibration FILE --correspondences FILE --out DIR`: the
// laser points drawn into each colour image by camera_from_laser, coloured by their
// distance to the board plane (pipeline/color_overlay.h).
#include <iostream>
#include <memory>

#include "lkcalib/cli/commands.h"
#include "lkcalib/pipeline/color_overlay.h"

namespace lkcalib {

CommandRunner AddOverlayCommand(CLI::App* app) {
  auto args = std::make_shared<OverlayRequest>();
  app->add_option("--dataset", args->dataset, "Dataset folder with a colour and a laser stream")
      ->required();
  app->add_option("--calibration", args->calibration,
                  "lkcalib-calibration/1 with camera_from_laser (parent_frame: camera)")
      ->required();
  app->add_option("--method", args->method, "Which method's transform")->capture_default_str();
  app->add_option("--correspondences", args->correspondences,
                  "The board planes (extract --camera color), to colour points by distance");
  app->add_option("--intrinsics", args->intrinsics,
                  "camera_info YAML, instead of the dataset's intrinsics");
  app->add_option("--out", args->out, "Folder for NNN.png")->required();
  return [args] {
    WriteLaserOverlays(*args, std::cout);
    return 0;
  };
}

}  // namespace lkcalib
