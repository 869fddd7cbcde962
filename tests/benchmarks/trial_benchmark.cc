// One Monte-Carlo trial of a sweep (issue "Monte-Carlo sweeps"):
//   build/tests/trial_benchmark --benchmark_min_time=2
// BM_SimulatedTrial16Poses: the paper's chessboard capture rendered, extracted in memory
// and calibrated with every method (the paper's five and rt-depth) on one core; the counters split
// the time into rendering, extraction and solving (seconds a trial). Goal: <= 0.25 s a trial.
// BM_AnalyticTrial16Poses: the paper's methods on analytic correspondences (crlb_analytic;
// they have no depth camera, so no rt-depth).
// BM_SmokeSweep: experiments/sweeps/smoke.yaml whole (12 trials) on one thread into a fresh
// folder, as `lkcalib sweep --threads 1` runs it (config, trials, SQLite, the output
// files); the counter `trials` says how many, so that a trial's share is time / trials.
// BM_EmbreeBareIntersect16: bare_frame.h's yardstick, the trial's ratio is to it.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "bare_frame.h"
#include "lkcalib/calib/registry.h"
#include "lkcalib/experiment/sweep.h"
#include "lkcalib/experiment/trial.h"
#include "lkcalib/io/yaml_fields.h"

namespace lkcalib {
namespace {

void BM_SimulatedTrial16Poses(benchmark::State& state) {
  sim::SimulationConfig config = sim::ParseSimulationConfig(
      LoadYamlWithBase(std::string(LKCALIB_SOURCE_DIR) + "/experiments/sim/paper_chessboard.yaml"),
      "paper_chessboard.yaml");
  config.threads = 1;
  ExtractionOptions extraction;  // experiments/paper.yaml's
  extraction.plane.distance_threshold = 0.02;
  extraction.line.ransac_threshold = 0.07;
  extraction.line.project_onto_line = true;
  SolverOptions solver;
  solver.rt.compute_covariance = false;
  const std::vector<std::string> methods = AvailableMethodNames();
  double render = 0, extract = 0, solve = 0, bound = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    config.seed = seed++;
    const TrialOutcome outcome = RunSimulatedTrial(config, extraction, methods, solver);
    render += outcome.render_s;
    extract += outcome.extract_s;
    solve += outcome.solve_s;
    bound += outcome.bound_s;
    benchmark::DoNotOptimize(outcome.methods.data());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["render_s"] = render / n;
  state.counters["extract_s"] = extract / n;
  state.counters["solve_s"] = solve / n;
  state.counters["bound_s"] = bound / n;
}
BENCHMARK(BM_SimulatedTrial16Poses)->Unit(benchmark::kMillisecond);

void BM_AnalyticTrial16Poses(benchmark::State& state) {
  SyntheticOptions options;
  options.range_noise = 0.005;
  SolverOptions solver;
  solver.rt.compute_covariance = false;
  std::vector<std::string> methods;
  for (const std::string& method : AvailableMethodNames())
    if (!FindSolver(method)->needs_depth_camera) methods.push_back(method);
  for (auto _ : state) {
    ++options.seed;
    benchmark::DoNotOptimize(RunAnalyticTrial(options, methods, solver).methods.data());
  }
}
BENCHMARK(BM_AnalyticTrial16Poses)->Unit(benchmark::kMillisecond);

void BM_SmokeSweep(benchmark::State& state) {
  const std::string config = std::string(LKCALIB_SOURCE_DIR) + "/experiments/sweeps/smoke.yaml";
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("lkcalib_bench_sweep_" + std::to_string(getpid()));
  SweepOptions options;
  options.threads = 1;
  int trials = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove_all(out);
    state.ResumeTiming();
    trials = RunSweep(config, out.string(), options).ran;
  }
  std::filesystem::remove_all(out);
  state.counters["trials"] = trials;
}
BENCHMARK(BM_SmokeSweep)->Unit(benchmark::kMillisecond);

// The yardstick, in this binary too: the trial's ratio to 16 bare frames is taken within
// one interleaved run.
BENCHMARK(sim::bench::BM_EmbreeBareIntersect16)
    ->Name("BM_EmbreeBareIntersect16")
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lkcalib

BENCHMARK_MAIN();
