#include "sim/synthetic/synthetic_correspondences.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "lkcalib/common/random.h"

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

// One target pose whose scan line crosses the target; false when the draw misses it.
bool DrawPose(const SyntheticOptions& options, const RigidTransform& depth_from_laser,
              Random* random, Plane* plane, Eigen::Vector3d* target_centre,
              std::vector<Eigen::Vector2d>* points) {
  const double distance = random->Uniform(options.min_distance, options.max_distance);
  const double azimuth =
      random->Uniform(-options.max_azimuth_deg, options.max_azimuth_deg) * kDegree;
  const double height = random->Uniform(-0.3, 0.3) * options.target_size;
  const Eigen::Vector3d centre_in_laser(distance * std::cos(azimuth), distance * std::sin(azimuth),
                                        height);
  const Eigen::Vector3d centre = depth_from_laser * centre_in_laser;
  *target_centre = centre;

  // Facing the depth camera, then tilted about the depth y (yaw) and x (pitch) axes.
  const double yaw = random->Uniform(-options.max_tilt_deg, options.max_tilt_deg) * kDegree;
  const double pitch = random->Uniform(-options.max_tilt_deg, options.max_tilt_deg) * kDegree;
  const Eigen::Vector3d normal =
      (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()) * centre.normalized())
          .normalized();
  *plane = Plane{normal, normal.dot(centre)}.Canonical();

  // The target's own axes, for clipping the scan line to the square.
  Eigen::Vector3d up = -Eigen::Vector3d::UnitY() + normal.y() * normal;
  up.normalize();
  const Eigen::Vector3d right = up.cross(normal).normalized();

  // Scan line in the laser frame: m . p = offset, m = R^T n, offset = d - n.t.
  const Eigen::Vector3d m = depth_from_laser.rotation.transpose() * normal;
  const double offset = plane->distance - normal.dot(depth_from_laser.translation);
  const Eigen::Vector2d m2(m.x(), m.y());
  if (m2.norm() < 0.2) return false;  // target nearly parallel to the scan plane
  const Eigen::Vector2d foot = offset * m2 / m2.squaredNorm();
  const Eigen::Vector2d direction = Eigen::Vector2d(-m2.y(), m2.x()).normalized();

  double s_min = -std::numeric_limits<double>::infinity();
  double s_max = std::numeric_limits<double>::infinity();
  const double half = 0.5 * options.target_size;
  for (const Eigen::Vector3d& axis : {right, up}) {
    const double alpha = axis.dot(depth_from_laser * LiftLaserPoint(foot) - centre);
    const double beta = axis.dot(depth_from_laser.rotation * LiftLaserPoint(direction));
    if (std::abs(beta) < 1e-12) {
      if (std::abs(alpha) > half) return false;
      continue;
    }
    const double a = (-half - alpha) / beta;
    const double b = (half - alpha) / beta;
    s_min = std::max(s_min, std::min(a, b));
    s_max = std::min(s_max, std::max(a, b));
  }
  if (!(s_max - s_min > 0.2 * options.target_size)) return false;

  points->clear();
  const int n = options.points_per_pose;
  const double margin = 0.02 * (s_max - s_min);
  for (int i = 0; i < n; ++i) {
    const double fraction = n == 1 ? 0.5 : static_cast<double>(i) / (n - 1);
    const Eigen::Vector2d exact =
        foot + (s_min + margin + fraction * (s_max - s_min - 2 * margin)) * direction;
    const double range = exact.norm();
    points->push_back(exact * (range + random->Gaussian(options.range_noise)) / range);
  }
  return true;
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

  for (int j = 0; j < options.num_poses; ++j) {
    PoseObservation observation;
    observation.id = j;
    Plane plane;
    Eigen::Vector3d centre;
    while (!DrawPose(options, scene.depth_from_laser, &random, &plane, &centre,
                     &observation.points_in_laser)) {
    }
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
    observation.plane_in_depth = observed.Canonical();
    scene.observations.push_back(std::move(observation));
  }
  return scene;
}

}  // namespace lkcalib
