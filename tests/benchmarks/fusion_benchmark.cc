// BM_FuseFrame: one 640x480 depth frame into a 682-beam scan (fusion/fuse_scan.h), one
// core. The frame is tests/fusion/room_scene.h's room: a floor 0.3 m below the laser, a
// wall at 3 m and a table apron at 2 m, every pixel valid (no zero is skipped).
#include <benchmark/benchmark.h>

#include <cmath>

#include "fusion/room_scene.h"
#include "lkcalib/fusion/fuse_scan.h"

namespace {

using lkcalib::DepthImage;
using lkcalib::DepthIntrinsics;

void BM_FuseFrame(benchmark::State& state) {
  const DepthIntrinsics k;
  const DepthImage depth = lkcalib::fusion_test::RenderRoom(k);
  const lkcalib::LaserGeometry geometry;  // 682 beams, URG-04LX
  lkcalib::LaserScanRecord laser;
  laser.ranges.assign(geometry.beams, 3.0);
  lkcalib::FusionOptions options;
  options.min_height = -0.25;
  for (auto _ : state) {
    lkcalib::FusedScan fused = lkcalib::FuseScan(
        depth, k, lkcalib::fusion_test::RoomDepthFromLaser(), geometry, laser, options);
    benchmark::DoNotOptimize(fused.ranges.data());
  }
  state.SetItemsProcessed(state.iterations() * k.width * k.height);
}
BENCHMARK(BM_FuseFrame)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
