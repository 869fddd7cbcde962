#include "lkcalib/calib/rig.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <map>

#include "lkcalib/calib/observability.h"
#include "lkcalib/calib/plane_covariance.h"
#include "lkcalib/calib/plane_registration.h"
#include "lkcalib/calib/registry.h"
#include "lkcalib/calib/rig_joint.h"
#include "lkcalib/common/error.h"
#include "lkcalib/common/format.h"

namespace lkcalib {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Matrix12d = Eigen::Matrix<double, 12, 12>;

// camera_from_laser measured against camera_from_depth * depth_from_laser, each link with
// its covariance.
LinkDifference Loop(const RigLink links[3], double significance) {
  const Eigen::Matrix<double, 6, 12> m =
      CompositionJacobian(links[kDepthFromLaser].transform, links[kCameraFromDepth].transform);
  Matrix12d parts = Matrix12d::Zero();
  parts.topLeftCorner<6, 6>() = links[kDepthFromLaser].covariance;
  parts.bottomRightCorner<6, 6>() = links[kCameraFromDepth].covariance;
  const Matrix6d covariance = m * parts * m.transpose() + links[kCameraFromLaser].covariance;
  return CompareLinks(links[kCameraFromDepth].transform * links[kDepthFromLaser].transform,
                      links[kCameraFromLaser].transform, covariance, significance);
}

// The sum of a pose's squared laser residuals at x.
double SquaredResiduals(const PoseObservation& pose, const RigidTransform& x) {
  double sum = 0.0;
  for (const Eigen::Vector2d& p : pose.points_in_laser) {
    const double r = LaserResidualAt(pose, p, x).r;
    sum += r * r;
  }
  return sum;
}

double PointSigma(const std::vector<PoseObservation>& observations, const RigidTransform& x) {
  double sum = 0.0;
  for (const PoseObservation& pose : observations) sum += SquaredResiduals(pose, x);
  return std::max(std::sqrt(sum / std::max(CountPoints(observations) - 6, 1)), 1e-12);
}

// rt on one laser block, after its observability check.
RigLink LaserLink(const std::vector<PoseObservation>& observations, const std::string& source,
                  const RigOptions& options, const std::string& what) {
  ObservabilityOptions observability;
  observability.min_normal_spread_deg = options.min_normal_spread_deg;
  observability.source = source;
  CheckObservability(observations, observability);
  SolverOptions solver = options.solver;
  solver.rt.compute_covariance = true;
  const MethodsOutcome outcome = RunMethods(observations, {"linear", "rt"}, solver);
  if (!outcome.ok()) throw InputError(source + ": " + outcome.failure);
  const SolverResult& rt = outcome.results.back();
  RigLink link;
  link.transform = rt.depth_from_laser;
  link.covariance = rt.covariance.value_or(Matrix6d::Zero());
  link.from = "rt on " + what + " (" + std::to_string(observations.size()) + " poses)";
  return link;
}

double PoseRms(const PoseObservation& pose, const RigidTransform& x) {
  return pose.points_in_laser.empty()
             ? 0.0
             : std::sqrt(SquaredResiduals(pose, x) / pose.points_in_laser.size());
}

std::string DifferenceProse(const LinkDifference& d) {
  return Fixed(d.rotation_deg(), 3) + " deg / " + Fixed(d.translation_mm(), 1) + " mm (chi2 " +
         Fixed(d.chi2, 1) + " on 6, " + PValueText(d.p) + ")";
}

std::string Verdict(const RigSolution& s) {
  std::string off;
  for (const GivenLinkTest& test : s.given) {
    if (test.against_data.agrees) continue;
    off += std::string(off.empty() ? "" : "; ") + kRigLinkNames[test.given.link] + " as given (" +
           test.given.source + ") is off: " + DifferenceProse(test.against_data) +
           " from what its own data say, and the loop with it " +
           (test.loop_with_it.agrees ? "closes" : "does not close");
  }
  if (!off.empty()) return off;
  if (s.loop.agrees) {
    return "the loop closes: camera_from_laser and camera_from_depth x depth_from_laser agree to " +
           DifferenceProse(s.loop) +
           (s.given.empty() ? std::string() : ", and every given link agrees with its data");
  }
  return "the loop does not close: camera_from_laser and camera_from_depth x depth_from_laser "
         "differ by " +
         DifferenceProse(s.loop) +
         (s.given.empty()
              ? "; one loop of three links cannot say which is off: give a link you trust "
                "(a factory camera_from_depth, an earlier calibration) to test it"
              : "; the given links agree with their data, so the links not given disagree");
}

std::vector<PlanePair> PairsOf(const std::vector<PoseObservation>& depth,
                               const std::vector<PoseObservation>& color) {
  std::map<int, const PoseObservation*> color_by_id;
  for (const PoseObservation& pose : color) color_by_id[pose.id] = &pose;
  std::vector<PlanePair> pairs;
  for (const PoseObservation& pose : depth) {
    const auto found = color_by_id.find(pose.id);
    if (found != color_by_id.end())
      pairs.push_back({pose.id, pose.plane_in_camera, found->second->plane_in_camera});
  }
  return pairs;
}

// The pair furthest from the others, when it is further than options.max_pair_z robust
// sigmas: the angle's sigma from its median (a Rayleigh variable's median is 1.1774 sigma),
// the distance's from its median absolute value (1.4826 MAD).
std::optional<RigRejectedPose> WorstPair(const std::vector<PlanePair>& pairs,
                                         const PlaneRegistration& registration,
                                         const RigOptions& options) {
  std::vector<double> angles, distances;
  for (const PlanePair& pair : pairs) {
    const PlanePairResidual residual = PlanePairResidualAt(pair, registration.b_from_a);
    angles.push_back(residual.angle);
    distances.push_back(std::abs(residual.distance));
  }
  auto median = [](std::vector<double> values) {
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
  };
  const double angle_sigma = std::max(median(angles) / 1.1774, 1e-12);
  const double distance_sigma = std::max(1.4826 * median(distances), 1e-12);
  std::optional<RigRejectedPose> worst;
  for (size_t k = 0; k < pairs.size(); ++k) {
    const double z = std::max(angles[k] / angle_sigma, distances[k] / distance_sigma);
    if (z > options.max_pair_z && (!worst || z > worst->z))
      worst = RigRejectedPose{pairs[k].id, angles[k], distances[k], z};
  }
  return worst;
}

std::vector<PoseObservation> Without(const std::vector<PoseObservation>& poses,
                                     const std::vector<RigRejectedPose>& rejected) {
  std::vector<PoseObservation> kept;
  for (const PoseObservation& pose : poses) {
    const bool out = std::any_of(rejected.begin(), rejected.end(),
                                 [&](const RigRejectedPose& r) { return r.id == pose.id; });
    if (!out) kept.push_back(pose);
  }
  return kept;
}

}  // namespace

LinkDifference CompareLinks(const RigidTransform& a, const RigidTransform& b,
                            const Matrix6d& covariance, double significance) {
  LinkDifference difference;
  difference.delta << LogRotation(a.rotation * b.rotation.transpose()),
      a.translation - b.translation;
  difference.covariance = covariance;
  const Eigen::LDLT<Matrix6d> ldlt(covariance);
  difference.chi2 = difference.delta.dot(ldlt.solve(difference.delta));
  if (!std::isfinite(difference.chi2) || difference.chi2 < 0.0) difference.chi2 = 0.0;
  const boost::math::chi_squared distribution(6.0);
  difference.p = boost::math::cdf(boost::math::complement(distribution, difference.chi2));
  difference.agrees = difference.p >= significance;
  return difference;
}

double LinkDifference::rotation_deg() const { return delta.head<3>().norm() * 180.0 / kPi; }
double LinkDifference::translation_mm() const { return 1e3 * delta.tail<3>().norm(); }

double RigPoseCheck::Worst() const {
  return std::max({laser_depth, laser_camera, normal, distance});
}

RigSolution SolveRig(const std::vector<PoseObservation>& depth_in,
                     const std::vector<PoseObservation>& color_in,
                     const std::vector<GivenLink>& given, const RigOptions& options) {
  RigSolution solution;
  solution.depth_poses = static_cast<int>(depth_in.size());
  solution.color_poses = static_cast<int>(color_in.size());
  RigLink* separate = solution.separate;
  std::vector<PlanePair> pairs = PairsOf(depth_in, color_in);
  std::optional<PlaneRegistration> registration;
  for (;;) {
    std::string failure;
    registration = RegisterPlanes(pairs, options.min_normal_spread_deg, &failure);
    if (!registration) {
      throw InputError(options.depth_source + " and " + options.color_source + ": " + failure);
    }
    std::optional<RigRejectedPose> worst = WorstPair(pairs, *registration, options);
    if (!worst || pairs.size() <= 4 ||
        static_cast<int>(solution.rejected.size()) + 1 > solution.depth_poses / 4)
      break;
    solution.rejected.push_back(*worst);
    pairs.erase(std::find_if(pairs.begin(), pairs.end(),
                             [&](const PlanePair& pair) { return pair.id == worst->id; }));
  }
  const std::vector<PoseObservation> depth = Without(depth_in, solution.rejected);
  const std::vector<PoseObservation> color = Without(color_in, solution.rejected);
  std::map<int, const PoseObservation*> color_by_id;
  for (const PoseObservation& pose : color) color_by_id[pose.id] = &pose;
  separate[kCameraFromDepth].transform = registration->b_from_a;
  separate[kCameraFromDepth].covariance = registration->covariance;
  separate[kCameraFromDepth].from =
      "the planes seen by both cameras (" + std::to_string(pairs.size()) + " poses)";
  solution.normal_sigma = registration->normal_sigma;
  solution.distance_sigma = registration->distance_sigma;

  // The depth planes' own error, which no depth extraction states: what the pairs'
  // residuals show less what the colour planes' stated covariance explains, at least a
  // tenth of what they show; isotropic about each normal. rt's covariance of
  // depth_from_laser then counts it as it counts the colour planes'.
  double color_normal = 0.0, color_distance = 0.0;
  for (const PlanePair& pair : pairs) {
    const PoseObservation& pose = *color_by_id[pair.id];
    if (!pose.plane_covariance) continue;
    color_normal += pose.plane_covariance->topLeftCorner<3, 3>().trace() / 2.0;
    color_distance += (*pose.plane_covariance)(3, 3);
  }
  const double sn2 = registration->normal_sigma * registration->normal_sigma;
  const double sd2 = registration->distance_sigma * registration->distance_sigma;
  const double own_normal = std::max(sn2 - color_normal / pairs.size(), 0.1 * sn2);
  const double own_distance = std::max(sd2 - color_distance / pairs.size(), 0.1 * sd2);
  solution.depth_normal_sigma = std::sqrt(own_normal);
  solution.depth_distance_sigma = std::sqrt(own_distance);
  std::vector<PoseObservation> depth_planes = depth;
  for (PoseObservation& pose : depth_planes) {
    if (pose.plane_covariance) continue;
    const Eigen::Vector3d& n = pose.plane_in_camera.normal;
    Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();
    covariance.topLeftCorner<3, 3>() =
        own_normal * (Eigen::Matrix3d::Identity() - n * n.transpose());
    covariance(3, 3) = own_distance;
    pose.plane_covariance = covariance;
  }

  separate[kDepthFromLaser] =
      LaserLink(depth_planes, options.depth_source, options, "the depth planes");
  separate[kCameraFromLaser] = LaserLink(color, options.color_source, options, "the colour planes");

  JointRigInput input;
  input.depth = &depth_planes;
  input.color = &color;
  input.laser_depth_sigma = PointSigma(depth, separate[kDepthFromLaser].transform);
  input.laser_camera_sigma = PointSigma(color, separate[kCameraFromLaser].transform);
  input.pair_variance = Eigen::Vector4d(sn2, sn2, sn2, sd2);
  solution.laser_depth_sigma = input.laser_depth_sigma;
  solution.laser_camera_sigma = input.laser_camera_sigma;
  const JointRigEstimate estimate = EstimateJointRig(input, separate[kDepthFromLaser].transform,
                                                     separate[kCameraFromDepth].transform);
  solution.iterations = estimate.iterations;
  const RigidTransform& dl = estimate.depth_from_laser;
  const RigidTransform& cd = estimate.camera_from_depth;
  const Eigen::Matrix<double, 12, 12>& covariance = estimate.covariance;
  RigLink* joint = solution.joint;
  const std::string from = "jointly from the three blocks";
  joint[kDepthFromLaser] = {dl, covariance.topLeftCorner<6, 6>(), from};
  joint[kCameraFromDepth] = {cd, covariance.bottomRightCorner<6, 6>(), from};
  const Eigen::Matrix<double, 6, 12> m = CompositionJacobian(dl, cd);
  joint[kCameraFromLaser] = {cd * dl, m * covariance * m.transpose(), from};

  solution.loop = Loop(separate, options.significance);
  for (const GivenLink& link : given) {
    GivenLinkTest test;
    test.given = link;
    test.against_data =
        CompareLinks(link.transform, separate[link.link].transform,
                     separate[link.link].covariance + link.covariance, options.significance);
    RigLink with_it[3] = {separate[0], separate[1], separate[2]};
    with_it[link.link] = {link.transform, Matrix6d::Zero(), link.source};
    test.loop_with_it = Loop(with_it, options.significance);
    solution.given.push_back(test);
  }

  std::map<int, const PoseObservation*> depth_by_id;
  for (const PoseObservation& pose : depth) depth_by_id[pose.id] = &pose;
  const RigidTransform cl = cd * dl;
  for (const PlanePair& pair : pairs) {
    const PlanePairResidual residual = PlanePairResidualAt(pair, cd);
    RigPoseCheck check;
    check.id = pair.id;
    check.laser_depth = PoseRms(*depth_by_id[pair.id], dl) / input.laser_depth_sigma;
    check.laser_camera = PoseRms(*color_by_id[pair.id], cl) / input.laser_camera_sigma;
    check.normal = residual.angle / (std::sqrt(2.0) * registration->normal_sigma);
    check.distance = std::abs(residual.distance) / registration->distance_sigma;
    solution.poses.push_back(check);
  }
  solution.verdict = Verdict(solution);
  return solution;
}

}  // namespace lkcalib
