#include "lkcalib/experiment/runner.h"

#include <cmath>
#include <filesystem>

#include "lkcalib/calib/observability.h"
#include "lkcalib/calib/registry.h"
#include "lkcalib/calib/solvers/rotation_translation_depth.h"
#include "lkcalib/common/error.h"
#include "lkcalib/eval/metrics.h"
#include "lkcalib/eval/summary.h"
#include "lkcalib/io/correspondences.h"
#ifdef LKCALIB_HAVE_EMBREE
#include "sim/simulator.h"
#endif

namespace lkcalib {
namespace {

namespace fs = std::filesystem;

void Append(const std::vector<PointError>& errors, ErrorSample* sample) {
  for (const PointError& e : errors) {
    sample->pose.push_back(e.pose_id);
    sample->point.push_back(e.point_index);
    sample->orthogonal.push_back(std::abs(e.orthogonal));
    sample->beam.push_back(std::abs(e.beam));
  }
}

std::vector<SolverResult> Calibrate(const std::vector<PoseObservation>& observations,
                                    const std::vector<std::string>& methods,
                                    const SolverOptions& options, const std::string& source) {
  MethodsOutcome outcome = RunMethods(observations, methods, options);
  if (!outcome.ok()) throw InputError(source + ": " + outcome.failure);
  return std::move(outcome.results);
}

}  // namespace

TargetRun RunTarget(const TargetSpec& spec, const ExperimentConfig& config,
                    const std::string& out) {
  TargetRun run;
  run.name = spec.name;
  run.dataset_folder = spec.dataset;
  if (!spec.simulate.empty()) {
#ifdef LKCALIB_HAVE_EMBREE
    run.dataset_folder = (fs::path(out) / "datasets" / spec.name).string();
    fs::remove_all(run.dataset_folder);
    const sim::SimulationConfig simulation =
        sim::ParseSimulationConfig(ResolvedSimConfig(spec), spec.simulate);
    run.unit_error = sim::DescribeUnitError(simulation.depth_camera);
    run.true_extras = DepthUnitTruth(sim::TrueDepthCorrection(simulation.depth_camera));
    run.resolved_sim_config = simulation.resolved;
    sim::Simulate(simulation, run.dataset_folder);
#else
    throw InputError(config.path + ": target " + spec.name +
                     ": simulate: this build has no simulator (Embree not found)");
#endif
  }
  const Dataset dataset = ReadDataset(run.dataset_folder);
  run.ground_truth = dataset.depth_from_laser;
  run.extraction = ExtractDataset(dataset, config.extraction, config.figure_pose);
  run.observations = run.extraction.correspondences.poses;
  ObservabilityOptions observability;
  observability.source = run.dataset_folder;
  CheckObservability(run.observations, observability);
  SolverOptions options;
  options.depth_unit.baseline_focal = NominalBaselineFocal(run.extraction.correspondences);
  run.results = Calibrate(run.observations, config.methods, options, run.dataset_folder);
  for (const SolverResult& result : run.results) {
    // rt-depth's errors on the planes it corrected (calib/solver.h).
    Append(ComputePointErrors(CorrectedObservations(run.observations, result),
                              result.depth_from_laser),
           &run.in_sample[result.method]);
  }
  if (config.leave_one_pose_out) {
    SolverOptions lopo_options = options;
    lopo_options.rt.compute_covariance = false;
    for (size_t j = 0; j < run.observations.size(); ++j) {
      std::vector<PoseObservation> rest;
      for (size_t k = 0; k < run.observations.size(); ++k) {
        if (k != j) rest.push_back(run.observations[k]);
      }
      const std::vector<SolverResult> results =
          Calibrate(rest, config.methods, lopo_options,
                    run.dataset_folder + " without pose " + std::to_string(run.observations[j].id));
      for (const SolverResult& result : results) {
        // The held-out plane corrected by the correction found without it.
        Append(ComputePointErrors(CorrectedObservations({run.observations[j]}, result),
                                  result.depth_from_laser),
               &run.lopo[result.method]);
      }
    }
  }
  return run;
}

double MeanError(const TargetRun& run, const std::string& method, const std::string& metric,
                 bool lopo) {
  return SummarizeAbsolute((lopo ? run.lopo : run.in_sample).at(method).Values(metric)).mean;
}

}  // namespace lkcalib
