// The depth sensor model against bare ray casting, in one binary (issue "Simulator"):
//   build/tests/sim_benchmark --benchmark_min_time=0.5
// BM_RenderDepthFrame: a full 640x480 frame of the calibration scene through the Kinect
// model; BM_EmbreeBareIntersect16: the same rays with bare rtcIntersect16. Goal: the
// model costs at most 25 % on top. BM_LaserScan: one 682-beam scan, goal well under 1 ms.
#include <benchmark/benchmark.h>

#include "bare_frame.h"
#include "sim/simulator.h"

namespace lkcalib::sim {
namespace {

using bench::BM_EmbreeBareIntersect16;
using bench::SetFlushToZero;
using Fixture = bench::PaperFrame;
Fixture& Shared() { return bench::SharedPaperFrame(); }

// The paper config's sensor model producing the depth image. Argument 0: as is; 1: without
// lateral jitter (its rays are then exactly the bare benchmark's), to show what the jitter
// costs Embree; 2: also the raw disparity and the target mask, as `lkcalib simulate`; 3: the
// jitter in `ray` mode (jittered rays, no edge test), to split the edge mode's cost between
// Embree's and the edge test's.
void BM_RenderDepthFrame(benchmark::State& state) {
  SetFlushToZero();
  Fixture& f = Shared();
  DepthCameraConfig camera = f.config.depth_camera;
  if (state.range(0) == 1) camera.lateral_jitter_px = 0.0;
  if (state.range(0) == 3) camera.lateral_jitter_mode = "ray";
  DepthOutputs outputs;
  outputs.raw_disparity = outputs.target_mask = state.range(0) == 2;
  std::uint64_t frame = 0;
  DepthFrame depth;  // reused, as the bare benchmark reuses its buffer
  for (auto _ : state) {
    RenderDepthFrame(f.scene, f.world_from_depth, camera, 1, ++frame, 1, &depth, outputs);
    benchmark::DoNotOptimize(depth.depth_mm.data());
  }
  state.counters["rays/s"] =
      benchmark::Counter(640.0 * 480.0, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_LaserScan(benchmark::State& state) {
  SetFlushToZero();
  Fixture& f = Shared();
  std::uint64_t scan = 0;
  for (auto _ : state) {
    LaserScan result = SimulateScan(f.scene, RigidTransform(), f.config.laser, 1, ++scan);
    benchmark::DoNotOptimize(result.ranges.data());
  }
}

BENCHMARK(BM_EmbreeBareIntersect16)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderDepthFrame)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LaserScan)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace lkcalib::sim

BENCHMARK_MAIN();
