#include "lkcalib/experiment/trial.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <map>

#include "lkcalib/calib/cramer_rao_bound.h"
#include "lkcalib/calib/registry.h"
#include "lkcalib/calib/solvers/rotation_translation_depth.h"
#include "lkcalib/eval/metrics.h"
#include "lkcalib/geometry/transform_error.h"
#include "sim/laser_model.h"

namespace lkcalib {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// Pose j's correspondence from its simulated frame and scan, as ExtractDataset reads them
// from the files (the true beam interval when the options ask for it). The frame's depth
// is lent to the image and given back (no copy).
PoseExtraction ExtractSimulatedPose(int j, sim::SimulatedPose* simulated,
                                    const DepthIntrinsics& intrinsics,
                                    const ExtractionOptions& options) {
  DepthImage depth;
  depth.width = simulated->frame.width;
  depth.height = simulated->frame.height;
  depth.values.swap(simulated->frame.depth_mm);
  std::optional<std::array<int, 2>> beams;
  if (options.use_ground_truth_beams) beams = simulated->laser_beams;
  PoseExtraction extraction =
      ExtractPose(j, depth, intrinsics, simulated->roi, simulated->scan, beams, options);
  depth.values.swap(simulated->frame.depth_mm);
  return extraction;
}

// Every method on the observations, each on its own (OnFailure::kContinue): one method's
// failure leaves the others. `truth_extras`: the true values of the methods' extra
// parameters, when the capture was simulated.
std::vector<MethodTrial> SolveAll(const std::vector<PoseObservation>& observations,
                                  const RigidTransform& truth, const ExtraTruth& truth_extras,
                                  const std::vector<std::string>& methods,
                                  const SolverOptions& options) {
  std::vector<MethodTrial> trials;
  const MethodsOutcome outcome = RunMethods(observations, methods, options, OnFailure::kContinue);
  for (const MethodRun& run : outcome.runs) {
    const std::string& method = run.method;
    const std::optional<SolverResult>& result = run.result;
    MethodTrial trial;
    trial.method = method;
    trial.failure = run.failure;
    trial.solve_s = run.solve_s;
    if (result) {
      const TransformError error = ErrorBetween(result->depth_from_laser, truth);
      trial.ok = std::isfinite(error.rotation_rad) && std::isfinite(error.translation_m);
      if (!trial.ok) trial.failure = method + ": non-finite solution";
      trial.rot_err_deg = trial.ok ? error.rotation_deg() : 0.0;
      trial.trans_err_mm = trial.ok ? error.translation_mm() : 0.0;
      trial.converged = result->converged;
      if (trial.ok && result->extras) {
        trial.extra_errors = ExtraErrors(*result->extras, truth_extras);
      }
      double sum = 0.0;
      const std::vector<PointError> errors = ComputePointErrors(
          CorrectedObservations(observations, *result), result->depth_from_laser);
      for (const PointError& e : errors) {
        sum += std::abs(e.orthogonal);
        trial.orthogonal_errors.push_back(std::abs(e.orthogonal));
        if (std::isfinite(e.beam)) trial.beam_errors.push_back(std::abs(e.beam));
      }
      trial.reproj_mean_cm =
          errors.empty() ? 0.0 : 100.0 * sum / static_cast<double>(errors.size());
      if (!std::isfinite(trial.reproj_mean_cm)) trial.reproj_mean_cm = 0.0;
      trial.failure = trial.ok ? "" : trial.failure;
    }
    trials.push_back(trial);
  }
  return trials;
}

// Information of a plane (two tangent normal directions, then the distance) from the
// depth points of the target: each pixel's depth has sigma_z = 1.425e-3 z^2 (the model's
// anchor, results/sensors/), which moves the point along its ray.
Eigen::Matrix3d DepthPlaneInformation(const sim::SimulatedPose& pose,
                                      const sim::DepthCameraConfig& camera) {
  const Plane& plane = pose.plane_in_depth;
  Eigen::Vector3d b1, b2;
  TangentBasis(plane.normal, &b1, &b2);
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  const sim::DepthFrame& frame = pose.frame;
  // The target lies inside the ROI (the board's imaged box, grown): only its pixels.
  int u0 = 0, v0 = 0, u1 = frame.width - 1, v1 = frame.height - 1;
  if (pose.roi && pose.roi->box) {
    u0 = std::max(0, (*pose.roi->box)[0]);
    v0 = std::max(0, (*pose.roi->box)[1]);
    u1 = std::min(frame.width - 1, (*pose.roi->box)[2]);
    v1 = std::min(frame.height - 1, (*pose.roi->box)[3]);
  }
  // The pixels' ray directions, a column's and a row's once; the six distinct entries of
  // each h h^T / sigma^2 (the same quotients as Eigen's of the whole outer product).
  std::vector<double> ray_x(static_cast<size_t>(std::max(0, u1 - u0 + 1)));
  for (int u = u0; u <= u1; ++u) ray_x[u - u0] = (u - camera.cx) / camera.fx;
  double sums[6] = {0, 0, 0, 0, 0, 0};
  for (int v = v0; v <= v1; ++v) {
    const double ray_y = (v - camera.cy) / camera.fy;
    for (int u = u0; u <= u1; ++u) {
      const size_t i = static_cast<size_t>(v) * frame.width + u;
      if (!frame.target_mask[i] || !frame.depth_mm[i]) continue;
      const Eigen::Vector3d ray(ray_x[u - u0], ray_y, 1.0);
      const double along = plane.normal.dot(ray);
      if (std::abs(along) < 1e-6) continue;
      const double z = plane.distance / along;
      if (!(z > 0)) continue;
      const Eigen::Vector3d point = z * ray;
      const double sigma = std::abs(along) * 1.425e-3 * z * z;
      const double h0 = b1.dot(point), h1 = b2.dot(point), h2 = -1.0;
      const double variance = sigma * sigma;
      sums[0] += h0 * h0 / variance;
      sums[1] += h0 * h1 / variance;
      sums[2] += h0 * h2 / variance;
      sums[3] += h1 * h1 / variance;
      sums[4] += h1 * h2 / variance;
      sums[5] += h2 * h2 / variance;
    }
  }
  information << sums[0], sums[1], sums[2], sums[1], sums[3], sums[4], sums[2], sums[4], sums[5];
  return information;
}

}  // namespace

ExtractionResult ExtractSimulatedCapture(const sim::SimulationConfig& config,
                                         const ExtractionOptions& options,
                                         std::vector<sim::SimulatedPose>* poses) {
  const std::vector<RigidTransform> targets = sim::SampleCaptureTargets(config);
  const DepthIntrinsics intrinsics = sim::DatasetIntrinsics(config.depth_camera);
  sim::DepthOutputs outputs;
  outputs.raw_disparity = false;
  outputs.region = std::array<int, 4>{};  // the ROI only (SimulatePose)
  ExtractionResult result;
  result.correspondences.depth_camera = intrinsics;  // as ExtractDataset
  sim::SimulatedPose simulated;
  for (int j = 0; j < config.poses; ++j) {
    sim::SimulatePose(config, j, targets[j], outputs, &simulated);
    PoseExtraction extraction = ExtractSimulatedPose(j, &simulated, intrinsics, options);
    std::vector<Eigen::Vector3d>().swap(extraction.cloud);
    if (extraction.ok) result.correspondences.poses.push_back(extraction.observation);
    result.poses.push_back(std::move(extraction));
    if (poses) poses->push_back(simulated);
  }
  return result;
}

TrialOutcome RunSimulatedTrial(const sim::SimulationConfig& config,
                               const ExtractionOptions& extraction,
                               const std::vector<std::string>& methods,
                               const SolverOptions& solver_options) {
  TrialOutcome outcome;
  // Rendering and extraction are interleaved per pose; time them apart.
  const std::vector<RigidTransform> targets = sim::SampleCaptureTargets(config);
  const DepthIntrinsics intrinsics = sim::DatasetIntrinsics(config.depth_camera);
  sim::DepthOutputs outputs;
  outputs.raw_disparity = false;
  outputs.region = std::array<int, 4>{};  // the ROI only (SimulatePose)
  std::vector<PoseObservation> observations;
  std::vector<Plane> true_planes;
  std::vector<Eigen::Matrix3d> plane_information;
  std::vector<double> range_sigmas;
  sim::SimulatedPose simulated;
  for (int j = 0; j < config.poses; ++j) {
    const Clock::time_point render_start = Clock::now();
    sim::SimulatePose(config, j, targets[j], outputs, &simulated);
    outcome.render_s += Seconds(render_start);
    const Clock::time_point extract_start = Clock::now();
    const PoseExtraction pose = ExtractSimulatedPose(j, &simulated, intrinsics, extraction);
    outcome.extract_s += Seconds(extract_start);
    if (!pose.ok) continue;
    observations.push_back(pose.observation);
    true_planes.push_back(simulated.plane_in_depth);
    const Clock::time_point plane_start = Clock::now();
    plane_information.push_back(DepthPlaneInformation(simulated, config.depth_camera));
    outcome.bound_s += Seconds(plane_start);
    for (const Eigen::Vector2d& p : pose.observation.points_in_laser)
      range_sigmas.push_back(sim::RangeSigma(config.laser, p.norm()));
  }
  outcome.poses_used = static_cast<int>(observations.size());
  outcome.points = CountPoints(observations);
  const RigidTransform& truth = config.rig.depth_from_laser;
  const Clock::time_point bound_start = Clock::now();
  CramerRaoTraces(
      FisherInformation(observations, true_planes, truth, range_sigmas, plane_information),
      &outcome.rot_crlb_trace, &outcome.trans_crlb_trace);
  outcome.bound_s += Seconds(bound_start);
  const Clock::time_point solve_start = Clock::now();
  SolverOptions options = solver_options;
  options.depth_unit.baseline_focal = intrinsics.baseline * intrinsics.fx;  // for rt-depth
  outcome.methods =
      SolveAll(observations, truth, DepthUnitTruth(sim::TrueDepthCorrection(config.depth_camera)),
               methods, options);
  outcome.solve_s = Seconds(solve_start);
  return outcome;
}

TrialOutcome RunAnalyticTrial(const SyntheticOptions& options,
                              const std::vector<std::string>& methods,
                              const SolverOptions& solver_options) {
  TrialOutcome outcome;
  const Clock::time_point render_start = Clock::now();
  const SyntheticScene scene = GenerateSyntheticCorrespondences(options);
  outcome.render_s = Seconds(render_start);
  outcome.poses_used = static_cast<int>(scene.observations.size());
  outcome.points = CountPoints(scene.observations);
  // Known planes when they are exact; otherwise their stated noise as plane information.
  std::vector<Eigen::Matrix3d> plane_information;
  if (options.normal_noise_deg > 0 || options.distance_noise > 0) {
    const double normal_sigma =
        std::max(options.normal_noise_deg, 1e-9) * 3.14159265358979323846 / 180.0;
    const double distance_sigma = std::max(options.distance_noise, 1e-12);
    const Eigen::Vector3d diagonal(1.0 / (normal_sigma * normal_sigma),
                                   1.0 / (normal_sigma * normal_sigma),
                                   1.0 / (distance_sigma * distance_sigma));
    plane_information.assign(scene.observations.size(), diagonal.asDiagonal());
  }
  const std::vector<double> range_sigmas(outcome.points, options.range_noise);
  CramerRaoTraces(FisherInformation(scene.observations, scene.true_planes, scene.depth_from_laser,
                                    range_sigmas, plane_information),
                  &outcome.rot_crlb_trace, &outcome.trans_crlb_trace);
  const Clock::time_point solve_start = Clock::now();
  outcome.methods =
      SolveAll(scene.observations, scene.depth_from_laser, {}, methods, solver_options);
  outcome.solve_s = Seconds(solve_start);
  return outcome;
}

}  // namespace lkcalib
