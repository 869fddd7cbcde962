// BM_FuseFrame: one 640x480 depth frame into a 682-beam scan (fusion/fuse_scan.h), one
// core. The frame is a room ray-cast here: a floor 0.3 m below the laser, a wall at 3 m
// and a table apron at 2 m, every pixel valid (the worst case: no zero is skipped).
#include <benchmark/benchmark.h>

#include <cmath>

#include "lkcalib/fusion/fuse_scan.h"

namespace {

using lkcalib::DepthImage;
using lkcalib::DepthIntrinsics;

lkcalib::RigidTransform DepthFromLaser() {
  lkcalib::RigidTransform transform;
  transform.rotation << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  transform.translation = Eigen::Vector3d(0, 0.1, 0);
  return transform;
}

DepthImage Room(const DepthIntrinsics& k) {
  const lkcalib::RigidTransform depth_from_laser = DepthFromLaser();
  const Eigen::Matrix3d laser_from_depth = depth_from_laser.rotation.transpose();
  const Eigen::Vector3d origin = laser_from_depth * -depth_from_laser.translation;
  DepthImage image{k.width, k.height, std::vector<std::uint16_t>(k.width * k.height, 0)};
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3d ray =
          laser_from_depth * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      double best = (3.0 - origin.x()) / ray.x();
      if (ray.z() < 0) best = std::min(best, (-0.3 - origin.z()) / ray.z());
      const double s = (2.0 - origin.x()) / ray.x();
      const Eigen::Vector3d hit = origin + s * ray;
      if (std::abs(hit.y()) < 0.5 && hit.z() > 0.4 && hit.z() < 0.6) best = std::min(best, s);
      image.values[v * k.width + u] = static_cast<std::uint16_t>(std::lround(best * 1000));
    }
  }
  return image;
}

void BM_FuseFrame(benchmark::State& state) {
  const DepthIntrinsics k;
  const DepthImage depth = Room(k);
  const lkcalib::LaserGeometry geometry;  // 682 beams, URG-04LX
  lkcalib::LaserScanRecord laser;
  laser.ranges.assign(geometry.beams, 3.0);
  lkcalib::FusionOptions options;
  options.min_height = -0.25;
  for (auto _ : state) {
    lkcalib::FusedScan fused =
        lkcalib::FuseScan(depth, k, DepthFromLaser(), geometry, laser, options);
    benchmark::DoNotOptimize(fused.ranges.data());
  }
  state.SetItemsProcessed(state.iterations() * k.width * k.height);
}
BENCHMARK(BM_FuseFrame)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
