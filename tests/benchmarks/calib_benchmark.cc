// Every solver on the paper's size (16 poses x 80 points) and on a large problem
// (1 000 poses x 700 points), plus the whole 16-pose calibration with all methods.
//   build/tests/calib_benchmark --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <map>

#include "calib/test_scenes.h"
#include "lkcalib/calib/registry.h"
#include "lkcalib/calib/solvers/linear.h"
#include "lkcalib/calib/solvers/rotation_translation.h"
#include "lkcalib/calib/solvers/rotation_translation_depth.h"
#include "lkcalib/calib/solvers/translation_only.h"
#include "lkcalib/synthetic/synthetic_correspondences.h"
#ifdef LKCALIB_HAVE_IPOPT
#include "lkcalib/calib/solvers/rotation_translation_ipopt.h"
#endif

namespace lkcalib {
namespace {

const SyntheticScene& Scene(int poses, int points) {
  static std::map<std::pair<int, int>, SyntheticScene> cache;
  auto it = cache.find({poses, points});
  if (it == cache.end()) {
    SyntheticOptions options;
    options.num_poses = poses;
    options.points_per_pose = points;
    options.range_noise = 0.01;
    options.normal_noise_deg = 1.0;
    options.distance_noise = 0.005;
    it = cache.emplace(std::make_pair(poses, points), GenerateSyntheticCorrespondences(options))
             .first;
  }
  return it->second;
}

template <typename Solve>
void RunNonlinear(benchmark::State& state, Solve solve) {
  const SyntheticScene& scene =
      Scene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const RigidTransform start = Ok(LinearSolver::Solve(scene.observations, {}, {})).depth_from_laser;
  SolverOptions options;
  options.rt.compute_covariance = false;
  options.depth_unit.baseline_focal = 0.075 * 575.8157;  // rt-depth
  for (auto _ : state) benchmark::DoNotOptimize(solve(scene.observations, start, options));
  state.counters["points"] = CountPoints(scene.observations);
}

void BM_Linear(benchmark::State& state) {
  const SyntheticScene& scene =
      Scene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state)
    benchmark::DoNotOptimize(Ok(LinearSolver::Solve(scene.observations, {}, {})));
}
void BM_TranslationOnly(benchmark::State& state) {
  RunNonlinear(state, TranslationOnlySolverSpec().solve);
}
void BM_RotationTranslation(benchmark::State& state) {
  RunNonlinear(state, RotationTranslationSolverSpec().solve);
}
void BM_Beam(benchmark::State& state) { RunNonlinear(state, BeamSolverSpec().solve); }
// rt's solve, then the 8-parameter refinement, its Jacobian and the 8x8 covariance.
void BM_RotationTranslationDepth(benchmark::State& state) {
  RunNonlinear(state, RotationTranslationDepthSolverSpec().solve);
}
#ifdef LKCALIB_HAVE_IPOPT
void BM_RotationTranslationIpopt(benchmark::State& state) {
  RunNonlinear(state, RotationTranslationIpoptSolverSpec().solve);
}
#endif

// What `lkcalib calibrate --methods all` computes, covariance included.
void BM_CalibrateAllMethods(benchmark::State& state) {
  const SyntheticScene& scene =
      Scene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const std::vector<std::string> methods = AvailableMethodNames();
  SolverOptions options;
  options.depth_unit.baseline_focal = 0.075 * 575.8157;  // rt-depth
  for (auto _ : state)
    benchmark::DoNotOptimize(Ok(RunMethods(scene.observations, methods, options)));
}

#define LKCALIB_SIZES Args({16, 80})->Args({1000, 700})->Unit(benchmark::kMillisecond)
BENCHMARK(BM_Linear)->LKCALIB_SIZES;
BENCHMARK(BM_TranslationOnly)->LKCALIB_SIZES;
BENCHMARK(BM_RotationTranslation)->LKCALIB_SIZES;
BENCHMARK(BM_RotationTranslationDepth)->LKCALIB_SIZES;
#ifdef LKCALIB_HAVE_IPOPT
BENCHMARK(BM_RotationTranslationIpopt)->LKCALIB_SIZES;
#endif
BENCHMARK(BM_Beam)->LKCALIB_SIZES;
BENCHMARK(BM_CalibrateAllMethods)->Args({16, 80})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lkcalib

BENCHMARK_MAIN();
