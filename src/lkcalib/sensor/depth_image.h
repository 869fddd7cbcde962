// A decoded depth frame and the pinhole model that turns it into points (the paper's
// Eq. 1 with R_K = I, t_K = 0): what io decodes from a dataset and the simulator renders,
// and what extraction reads.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "lkcalib/sensor/pinhole_camera.h"

namespace lkcalib {

// A depth camera's image: the pinhole (sensor/pinhole_camera.h; its depth is of the
// undistorted image) and the constants its stored values were converted with.
struct DepthIntrinsics : PinholeCamera {
  double baseline = 0.075;
  double depth_scale = 0.001;  // stored value x scale = metres
  // The Kinect's raw 11-bit value at infinite range: z = 8 fx baseline / (raw_offset - raw)
  // (2047 invalid); 0 when the data were not converted from raw disparity.
  double raw_offset = 0.0;
};

// Row-major stored depth values, 0 = invalid; value x depth_scale = metres.
struct DepthImage {
  int width = 0, height = 0;
  std::vector<std::uint16_t> values;
};

// The user's rough selection of the target in a depth image: a box [u_min, v_min,
// u_max, v_max] (pixels, inclusive) or a polygon of (u, v) vertices.
struct RegionOfInterest {
  std::optional<std::array<int, 4>> box;
  std::vector<std::array<double, 2>> polygon;
  bool Contains(double u, double v) const;
};

}  // namespace lkcalib
