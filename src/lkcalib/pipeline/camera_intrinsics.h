// `lkcalib camera-intrinsics`: a dataset's colour images of a board to the camera's
// intrinsics (vision/intrinsics_calibration.h), written as the camera_info YAML that ROS's
// camera_calibration writes (io/camera_info_yaml.h), which `import --color-intrinsics`,
// `extract --intrinsics` and ROS read.
#pragma once

#include <ostream>
#include <string>

#include "lkcalib/vision/intrinsics_calibration.h"

namespace lkcalib {

struct CameraIntrinsicsRequest {
  std::string dataset;
  std::string target;             // lkcalib-target/1; default DATASET/target.yaml
  std::string model = "pinhole";  // pinhole (plumb_bob) or fisheye (equidistant)
  std::string camera_name = "camera";
  int corner_window_px = 0;  // 0: half the corner spacing (vision/board_detection.h)
  std::string out;
};

// One line a pose (found or why not), the parameters, the warnings on `log`; InputError on
// bad input or too few views, nothing written then.
IntrinsicsResult CalibrateDatasetIntrinsics(const CameraIntrinsicsRequest& request,
                                            std::ostream& log);

}  // namespace lkcalib
