// Fusion of a depth frame into a laser scan (Devaux et al., RFIA 2014, Section 4): the
// depth points between two heights are moved into the laser frame with the calibration,
// projected onto the scan plane, binned on the laser's own angle grid, and the fused
// range of each beam is d(theta) = min(l(theta), l_K(theta)), so that a table top or a
// chair seat that the 2-D laser passes under still stops the robot.
//
// The paper's theta_K = 7 pi / 6 - atan(z / x) is its rig's special case (a fixed angle
// between its camera's axes and its laser's). In general, with depth_from_laser = (R, t)
// (p_depth = R p_laser + t, the paper's Eq. 2), a depth point p maps to the laser frame as
// q = R^T (p - t); its height above the scan plane is q_z (laser z up, REP-103), its beam
// angle theta_K = atan2(q_y, q_x) and its range in the plane hypot(q_x, q_y).
//
// Options and their meaning follow ROS's pointcloud_to_laserscan: points with q_z outside
// [min_height, max_height] (m, laser frame) are dropped (the floor, the ceiling; or the
// floor by its own plane, FusionOptions::floor_in_laser), so are
// ranges outside [range_min, range_max]; the angle grid is the laser's (angle_min,
// angle_increment, beams); a point's bin is floor((theta - angle_min) / increment + 1/2),
// the beam whose centre is nearest; a bin no point reaches is +inf (no return).
#pragma once

#include <optional>
#include <vector>

#include "lkcalib/geometry/depth_correction.h"
#include "lkcalib/geometry/plane.h"
#include "lkcalib/geometry/rigid_transform.h"
#include "lkcalib/sensor/depth_image.h"
#include "lkcalib/sensor/laser_scan.h"

namespace lkcalib {

struct FusionOptions {
  // m, laser frame (z up): set min_height a few cm above the floor (-laser height + 0.05)
  // to keep low obstacles and drop the floor; max_height is the robot's height.
  double min_height = -0.1;
  double max_height = 1.0;
  double range_min = 0.2, range_max = 8.0;  // m, in the scan plane
  int pixel_stride = 1;                     // every n-th pixel in u and v
  // The floor as a plane in the laser frame (n . q = d, n up; extraction/floor_plane.h
  // finds it by RANSAC): when given, points less than floor_clearance above it (the floor,
  // and anything below it) are dropped too, so a laser not parallel to the floor does not
  // see the floor rise into the band. min_height can then sit below the floor.
  std::optional<Plane> floor_in_laser;
  double floor_clearance = 0.05;  // m
};

enum class RangeSource { kNone, kLaser, kDepth };

struct FusedScan {
  std::vector<double> depth_ranges;  // l_K(theta) per beam, +inf when empty
  std::vector<double> ranges;        // d(theta) = min(l, l_K), +inf when neither
  std::vector<RangeSource> source;   // which of the two gave d(theta)
};

// `laser` may be empty of returns (all nullopt); its size must be geometry.beams.
// `unit`: rt-depth's correction of the depth unit, applied to every point first.
FusedScan FuseScan(const DepthImage& depth, const DepthIntrinsics& intrinsics,
                   const RigidTransform& depth_from_laser, const LaserGeometry& geometry,
                   const LaserScanRecord& laser, const FusionOptions& options,
                   const std::optional<DepthUnitCorrection>& unit = std::nullopt);

}  // namespace lkcalib
