#include "lkcalib/experiment/trial.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <cstdint>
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

// One image row of DepthPlaneInformation: for each pixel on the target with a depth, its
// point on the true plane along its ray (z = d / (n . ray)), h = (b1 . p, b2 . p) and the
// weight 1 / sigma^2 (sigma = |n . ray| 1.425e-3 z^2), and whether it counts (on the
// target, a depth, the ray not parallel to the plane, in front). Eigen's 3-vector dot
// sums (a0 b0 + a1 b1) + a2 b2, as here. Built for AVX-512 too and chosen at run time
// (no FMA: the same bits).
__attribute__((target_clones("avx512f", "default"))) void PlaneInformationRow(
    int columns, const std::uint8_t* __restrict mask, const std::uint16_t* __restrict depth,
    const double* __restrict ray_x, double ray_y, const double* __restrict normal, double distance,
    const double* __restrict b1, const double* __restrict b2, double* __restrict h0,
    double* __restrict h1, double* __restrict weight, std::uint8_t* __restrict counts) {
  for (int k = 0; k < columns; ++k) {
    const double along = (normal[0] * ray_x[k] + normal[1] * ray_y) + normal[2] * 1.0;
    const double z = distance / along;
    const double x = z * ray_x[k], y = z * ray_y, depth_z = z * 1.0;
    const double sigma = std::abs(along) * 1.425e-3 * z * z;
    h0[k] = (b1[0] * x + b1[1] * y) + b1[2] * depth_z;
    h1[k] = (b2[0] * x + b2[1] * y) + b2[2] * depth_z;
    weight[k] = 1.0 / (sigma * sigma);
    counts[k] = static_cast<std::uint8_t>((mask[k] != 0) & (depth[k] != 0) &
                                          (std::abs(along) >= 1e-6) & (z > 0));
  }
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
  // each h h^T / sigma^2 with h = (b1 . p, b2 . p, -1), summed in pixel order.
  const int columns = std::max(0, u1 - u0 + 1);
  std::vector<double> ray_x(columns), h0(columns), h1(columns), weight(columns);
  std::vector<std::uint8_t> counts(columns);
  for (int u = u0; u <= u1; ++u) ray_x[u - u0] = (u - camera.cx) / camera.fx;
  const double normal[3] = {plane.normal.x(), plane.normal.y(), plane.normal.z()};
  const double t1[3] = {b1.x(), b1.y(), b1.z()}, t2[3] = {b2.x(), b2.y(), b2.z()};
  double sums[6] = {0, 0, 0, 0, 0, 0};
  for (int v = v0; v <= v1; ++v) {
    const size_t row = static_cast<size_t>(v) * frame.width + u0;
    PlaneInformationRow(columns, frame.target_mask.data() + row, frame.depth_mm.data() + row,
                        ray_x.data(), (v - camera.cy) / camera.fy, normal, plane.distance, t1, t2,
                        h0.data(), h1.data(), weight.data(), counts.data());
    for (int k = 0; k < columns; ++k) {
      if (!counts[k]) continue;
      const double w0 = h0[k] * weight[k], w1 = h1[k] * weight[k];
      sums[0] += h0[k] * w0;
      sums[1] += h1[k] * w0;
      sums[2] -= w0;
      sums[3] += h1[k] * w1;
      sums[4] -= w1;
      sums[5] += weight[k];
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
