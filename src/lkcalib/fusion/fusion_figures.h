// The two pictures of a fused pose (issue 13), drawn with OpenCV imgproc (8-bit RGB;
// io/png.h encodes them: OpenCV's imgcodecs would pull GDAL into every start-up):
//   TopDownMap: the scan plane seen from above, as the paper's Figures 7 and 8: the
//     laser's returns, the depth camera's returns l_K(theta), the fused scan
//     d = min(l, l_K), the true obstacles when known, a 4 m circle and the robot as an
//     arrow (x forward is up, y left is left).
//   LaserOverlay: the laser's points moved into the depth frame with the calibration
//     (p_depth = R p_laser + t, the paper's Eq. 2) and projected with the intrinsics onto
//     the depth image, each coloured by its distance to the depth surface along the
//     camera's axis (|z_pixel - z_point|): green on the surface, red 5 cm or more off,
//     blue where the pixel has no depth. A right calibration puts the scan line on the
//     surfaces it hits; a wrong one shows as a red line or one off the objects.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lkcalib/fusion/fuse_scan.h"

namespace lkcalib {

struct Picture {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, 3 bytes a pixel
};

Picture TopDownMap(const LaserGeometry& geometry, const LaserScanRecord& laser,
                   const FusedScan& fused, const std::vector<std::optional<double>>* truth,
                   const std::string& title);

struct OverlayStatistics {
  int projected = 0;      // laser points that fall in the image in front of the camera
  int with_depth = 0;     // of them, on a pixel with depth
  double median_m = 0.0;  // median |z_pixel - z_point| over those (0 when none)
};

Picture LaserOverlay(const DepthImage& depth, const DepthIntrinsics& intrinsics,
                     const RigidTransform& depth_from_laser, const LaserGeometry& geometry,
                     const LaserScanRecord& laser, const std::optional<DepthUnitCorrection>& unit,
                     const std::string& title, OverlayStatistics* statistics);

}  // namespace lkcalib
