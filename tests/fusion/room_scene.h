// The analytic room of the fusion test and BM_FuseFrame: a depth frame ray-cast here from
// the floor (laser z = -0.3), a wall at laser x = 3 and a table apron (x = 2, |y| < 0.5,
// 0.4 < z < 0.6), with the camera 10 cm above the laser looking along its x axis. Every
// pixel sees something (the worst case for FuseScan: no zero is skipped).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "lkcalib/geometry/rigid_transform.h"
#include "lkcalib/sensor/depth_image.h"

namespace lkcalib::fusion_test {

// p_depth = R p_laser + t: camera z = laser x, camera x = -laser y, camera y = -laser z;
// the laser's origin is 0.1 m below the camera (camera y down).
inline RigidTransform RoomDepthFromLaser() {
  RigidTransform transform;
  transform.rotation << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  transform.translation = Eigen::Vector3d(0, 0.1, 0);
  return transform;
}

inline DepthImage RenderRoom(const DepthIntrinsics& k) {
  const RigidTransform depth_from_laser = RoomDepthFromLaser();
  const Eigen::Matrix3d laser_from_depth = depth_from_laser.rotation.transpose();
  const Eigen::Vector3d origin = laser_from_depth * -depth_from_laser.translation;
  DepthImage image{k.width, k.height,
                   std::vector<std::uint16_t>(static_cast<size_t>(k.width) * k.height, 0)};
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3d ray =
          laser_from_depth * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      double best = INFINITY;
      if (ray.z() < 0) best = std::min(best, (-0.3 - origin.z()) / ray.z());
      best = std::min(best, (3.0 - origin.x()) / ray.x());
      const double s = (2.0 - origin.x()) / ray.x();
      const Eigen::Vector3d hit = origin + s * ray;
      if (std::abs(hit.y()) < 0.5 && hit.z() > 0.4 && hit.z() < 0.6) best = std::min(best, s);
      // The ray's camera z is 1 a unit of s: s is the depth.
      if (best < 65.0) {
        image.values[static_cast<size_t>(v) * k.width + u] =
            static_cast<std::uint16_t>(std::lround(best * 1000));
      }
    }
  }
  return image;
}

}  // namespace lkcalib::fusion_test
