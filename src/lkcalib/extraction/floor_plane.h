// The floor in a depth frame, for the fusion (the paper's Section 4, issue 13): the floor
// found by PCL's RANSAC (extraction/depth_plane.h) among the depth points below the scan
// plane, in the laser frame (z up). With it the fusion drops the floor by its own plane
// instead of by a height band relative to the scan plane, which assumes a laser parallel
// to the floor: a laser pitched 1 deg puts the floor 5 cm into the band at 3 m.
#pragma once

#include <optional>

#include "lkcalib/extraction/depth_plane.h"
#include "lkcalib/geometry/depth_correction.h"
#include "lkcalib/geometry/plane.h"
#include "lkcalib/geometry/rigid_transform.h"
#include "lkcalib/sensor/depth_image.h"

namespace lkcalib {

struct FloorOptions {
  double distance_threshold = 0.02;  // m, RANSAC inliers
  int max_iterations = 500;
  int pixel_stride = 4;        // back-project every 4th pixel in u and v
  double max_tilt_deg = 15.0;  // the floor's normal within this of the laser's z
  int min_inliers = 500;
};

struct FloorFit {
  Plane plane_in_laser;  // n . q = d, n pointing up (n_z > 0), d < 0: the floor is below
  int num_inliers = 0;
  double rms = 0.0;       // m, of the inliers
  double tilt_deg = 0.0;  // angle between n and the laser's z
};

// The largest of up to three planes RANSAC finds one after the other among the points
// below the scan plane (q_z < 0) whose normal is within max_tilt_deg of the laser's z and
// which lies below the laser; empty when there is none (no floor in view).
// `unit` (rt-depth's unit correction) is applied to every point first, as the fusion does.
std::optional<FloorFit> FitFloorPlane(
    const DepthImage& depth, const DepthIntrinsics& intrinsics,
    const RigidTransform& depth_from_laser, const FloorOptions& options = FloorOptions(),
    const std::optional<DepthUnitCorrection>& unit = std::nullopt);

}  // namespace lkcalib
