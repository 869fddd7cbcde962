// The yardstick of the simulator's speed: one 640x480 frame of the paper's chessboard
// scene (experiments/sim/paper_chessboard.yaml, the first pose of seed 3) cast as bare
// rtcIntersect16 packets (CastBareDepthRays: the frame's rays, the hit distances, nothing
// of the sensor model). sim_benchmark and trial_benchmark both run it, so that a ratio
// to it is taken within one interleaved run (this machine's speed drifts by 10-30 %
// between runs minutes apart).
#pragma once

#include <benchmark/benchmark.h>
#include <pmmintrin.h>
#include <xmmintrin.h>

#include <string>
#include <vector>

#include "sim/depth_rays.h"
#include "sim/simulator.h"

namespace lkcalib::sim::bench {

struct PaperFrame {
  SimulationConfig config;  // the paper's chessboard capture
  Scene scene;
  RigidTransform world_from_depth;
  PaperFrame()
      : config(ReadSimulationConfig(std::string(LKCALIB_SOURCE_DIR) +
                                    "/experiments/sim/paper_chessboard.yaml")) {
    const std::vector<RigidTransform> poses = SampleTargetPoses(
        1, config.sampler, config.target, config.rig, config.depth_camera, /*seed=*/3);
    BuildCalibrationScene(config, poses[0], &scene);
    world_from_depth = config.rig.depth_from_laser.Inverse();
  }
};

inline PaperFrame& SharedPaperFrame() {
  static PaperFrame frame;
  return frame;
}

inline void SetFlushToZero() {
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

inline void BM_EmbreeBareIntersect16(benchmark::State& state) {
  SetFlushToZero();
  PaperFrame& f = SharedPaperFrame();
  std::vector<float> distances;
  for (auto _ : state) {
    CastBareDepthRays(f.scene, f.world_from_depth, f.config.depth_camera, &distances);
    benchmark::DoNotOptimize(distances.data());
  }
  state.counters["rays/s"] =
      benchmark::Counter(640.0 * 480.0, benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace lkcalib::sim::bench
