// The visual check of a camera-laser calibration: per pose, every laser point mapped into
// the colour camera by camera_from_laser and drawn into its image at the pixel the camera
// model projects it to (sensor/pinhole_camera.h), coloured by its signed distance to that
// pose's board plane (the correspondences'): green within 1 cm, through yellow to red at
// 5 cm, and small blue dots for points farther than 5 cm (the rest of the room). A right
// calibration puts a green line across the board; a wrong one, red or a line beside it.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "lkcalib/geometry/plane.h"
#include "lkcalib/geometry/rigid_transform.h"
#include "lkcalib/sensor/color_image.h"
#include "lkcalib/sensor/laser_scan.h"
#include "lkcalib/sensor/pinhole_camera.h"

namespace lkcalib {

struct OverlayStats {
  int drawn = 0;     // laser points inside the image
  int on_board = 0;  // of those, within 1 cm of the plane
};

// Draws into `image` (a copy of the camera's frame).
OverlayStats DrawLaserOverlay(const LaserScanRecord& scan, const RigidTransform& camera_from_laser,
                              const PinholeCamera& camera, const Plane* board_in_camera,
                              ColorImage* image);

struct OverlayRequest {
  std::string dataset, calibration, method = "rt", correspondences, intrinsics, out;
};

// `lkcalib overlay`: out/NNN.png for every pose with a colour frame and a scan; one line a
// pose on `log`. InputError on bad input (a calibration not camera_from_laser, a pose
// missing from the correspondences is drawn without plane colours).
void WriteLaserOverlays(const OverlayRequest& request, std::ostream& log);

}  // namespace lkcalib
