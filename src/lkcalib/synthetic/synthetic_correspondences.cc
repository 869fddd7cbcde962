#include "lkcalib/synthetic/synthetic_correspondences.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "lkcalib/common/random.h"
#include "lkcalib/synthetic/target_pose_sampler.h"

namespace lkcalib {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

Eigen::Matrix3d RandomSmallRotation(Random* random, double max_angle) {
  Eigen::Vector3d axis(random->Gaussian(), random->Gaussian(), random->Gaussian());
  if (axis.norm() < 1e-12) axis = Eigen::Vector3d::UnitZ();
  return Eigen::AngleAxisd(random->Uniform(-max_angle, max_angle), axis.normalized())
      .toRotationMatrix();
}

// Rotation by a Gaussian angle (sigma) about a random axis.
Eigen::Matrix3d GaussianRotation(Random* random, double sigma) {
  const Eigen::Vector3d omega(random->Gaussian(sigma), random->Gaussian(sigma),
                              random->Gaussian(sigma));
  if (omega.norm() == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(omega.norm(), omega.normalized()).toRotationMatrix();
}

// The laser points where the scan plane z = 0 (world = laser frame) crosses the board of
// world_from_target, evenly along the line, each with range noise along its beam.
std::vector<Eigen::Vector2d> ScanLinePoints(const RigidTransform& world_from_target,
                                            const BoardGeometry& board,
                                            const SyntheticOptions& options, Random* random) {
  const Eigen::Matrix3d& r = world_from_target.rotation;
  const double z0 = world_from_target.translation.z();
  std::vector<Eigen::Vector2d> points;
  const int n = options.points_per_pose;
  const double margin = 0.02 * board.width;
  for (int i = 0; i < n; ++i) {
    const double fraction = n == 1 ? 0.5 : static_cast<double>(i) / (n - 1);
    const double s = margin + fraction * (board.width - 2 * margin);
    const double t = -(z0 + r(2, 0) * s) / r(2, 1);  // z(s, t) = 0; r(2, 1) != 0 when sampled
    const Eigen::Vector3d p = world_from_target * Eigen::Vector3d(s, t, 0.0);
    const Eigen::Vector2d exact(p.x(), p.y());
    const double range = exact.norm();
    points.push_back(exact * (range + random->Gaussian(options.range_noise)) / range);
  }
  return points;
}

}  // namespace

RigidTransform PaperRigDepthFromLaser() {
  RigidTransform depth_from_laser;
  // Columns: the laser's x (forward), y (left), z (up) axes in the depth frame.
  depth_from_laser.rotation << 0, -1, 0,  //
      0, 0, -1,                           //
      1, 0, 0;
  depth_from_laser.translation = Eigen::Vector3d(0.0, 0.10, 0.0);  // 10 cm below (y down)
  return depth_from_laser;
}

SyntheticScene GenerateSyntheticCorrespondences(const SyntheticOptions& options) {
  Random random(options.seed);
  SyntheticScene scene;
  scene.depth_from_laser = PaperRigDepthFromLaser();
  scene.depth_from_laser.rotation =
      RandomSmallRotation(&random, options.rig_perturbation_deg * kDegree) *
      scene.depth_from_laser.rotation;
  scene.depth_from_laser.translation +=
      Eigen::Vector3d(random.Uniform(-1, 1), random.Uniform(-1, 1), random.Uniform(-1, 1)) *
      options.rig_perturbation_m;

  // The boards, by the sampler the simulator uses (target_pose_sampler.h): a square
  // target, the scan line anywhere across it, no floor, the OpenNI depth view.
  PoseSamplerConfig sampler;
  sampler.min_distance = options.min_distance;
  sampler.max_distance = options.max_distance;
  sampler.max_azimuth_deg = options.max_azimuth_deg;
  sampler.max_yaw_deg = options.max_tilt_deg;
  sampler.max_pitch_deg = options.max_tilt_deg;
  sampler.max_height_jitter = 0.3 * options.target_size;
  BoardGeometry board;
  board.width = board.height = board.band_top = options.target_size;
  board.anchor_t = 0.5 * options.target_size;
  RigPlacement rig;
  rig.depth_from_laser = scene.depth_from_laser;
  rig.laser_height = 1e3;  // no floor to stay above
  DepthView view;
  view.min_range = 0.3;
  view.max_range = 10.0;
  const std::vector<RigidTransform> boards =
      SampleTargetPoses(options.num_poses, sampler, board, rig, view, random.Index(1ULL << 62));

  for (int j = 0; j < options.num_poses; ++j) {
    PoseObservation observation;
    observation.id = j;
    const RigidTransform& world_from_target = boards[j];
    observation.points_in_laser = ScanLinePoints(world_from_target, board, options, &random);
    const Eigen::Vector3d centre =
        scene.depth_from_laser *
        (world_from_target * Eigen::Vector3d(0.5 * board.width, 0.5 * board.height, 0.0));
    const Eigen::Vector3d normal =
        scene.depth_from_laser.rotation * world_from_target.rotation.col(2);
    const Plane plane = Plane{normal, normal.dot(centre)}.Canonical();
    scene.true_planes.push_back(plane);
    // A plane fitted to the target's depth pixels errs by tilting about their centroid
    // (the target centre) and shifting along n, not by turning about the camera.
    Plane observed = plane;
    observed.normal = GaussianRotation(&random, options.normal_noise_deg * kDegree) * plane.normal;
    observed.distance = observed.normal.dot(centre) + random.Gaussian(options.distance_noise);
    if (j >= options.num_poses - options.num_bad_poses) {
      // The target moved between the depth frame and the scan: turned about its own
      // vertical axis and pushed back.
      observed.normal =
          Eigen::AngleAxisd(options.bad_pose_rotation_deg * kDegree, Eigen::Vector3d::UnitY()) *
          observed.normal;
      observed.distance = observed.normal.dot(centre) + options.bad_pose_offset;
    }
    observation.plane_in_camera = observed.Canonical();
    scene.observations.push_back(std::move(observation));
  }
  return scene;
}

}  // namespace lkcalib
