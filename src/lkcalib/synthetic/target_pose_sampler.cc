#include "lkcalib/synthetic/target_pose_sampler.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "lkcalib/common/error.h"
#include "lkcalib/common/random.h"

namespace lkcalib {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

// Where the scan plane z = 0 (world = laser frame) cuts the board: the t coordinate at
// the board's left and right edges; false when the board is parallel to the plane.
bool ScanLineHeights(const RigidTransform& world_from_target, const BoardGeometry& target,
                     double* t_left, double* t_right) {
  const Eigen::Matrix3d& r = world_from_target.rotation;
  const double z0 = world_from_target.translation.z();
  // z(s, t) = z0 + r(2,0) s + r(2,1) t = 0
  if (std::abs(r(2, 1)) < 1e-6) return false;
  *t_left = -z0 / r(2, 1);
  *t_right = -(z0 + r(2, 0) * target.width) / r(2, 1);
  return true;
}

bool Project(const RigidTransform& depth_from_world, const DepthView& camera,
             const Eigen::Vector3d& point_in_world) {
  const Eigen::Vector3d p = depth_from_world * point_in_world;
  if (p.z() < camera.min_range) return false;
  const double u = camera.fx * p.x() / p.z() + camera.cx;
  const double v = camera.fy * p.y() / p.z() + camera.cy;
  return u >= 0 && v >= 0 && u <= camera.width - 1 && v <= camera.height - 1 &&
         p.z() <= camera.max_range;
}

}  // namespace

bool PoseSamplerConfig::Check(std::string* error) const {
  if (!(min_distance > 0 && max_distance >= min_distance && max_azimuth_deg >= 0 &&
        max_yaw_deg >= 0 && max_yaw_deg < 80 && max_pitch_deg >= 0 && max_pitch_deg < 80 &&
        max_height_jitter >= 0 && max_attempts > 0)) {
    *error = "sampler: expected 0 < min_distance <= max_distance, angles in [0, 80) deg";
    return false;
  }
  return true;
}

std::vector<RigidTransform> SampleTargetPoses(int count, const PoseSamplerConfig& config,
                                              const BoardGeometry& target, const RigPlacement& rig,
                                              const DepthView& camera, std::uint64_t seed) {
  Random random(seed);
  const RigidTransform depth_from_world = rig.depth_from_laser;  // world = laser frame
  const double anchor_t = target.anchor_t;
  std::vector<RigidTransform> poses;
  int attempts = 0;
  while (static_cast<int>(poses.size()) < count) {
    if (++attempts > config.max_attempts) {
      throw InputError("sampler: no target pose satisfies the limits after " +
                       std::to_string(config.max_attempts) +
                       " draws (target inside the depth view, crossing the scan plane, above the "
                       "floor); widen the distances or reduce the tilts");
    }
    const double distance = random.Uniform(config.min_distance, config.max_distance);
    const double azimuth =
        random.Uniform(-config.max_azimuth_deg, config.max_azimuth_deg) * kDegree;
    const double yaw = random.Uniform(-config.max_yaw_deg, config.max_yaw_deg) * kDegree;
    const double pitch = random.Uniform(-config.max_pitch_deg, config.max_pitch_deg) * kDegree;
    const double jitter = random.Uniform(-config.max_height_jitter, config.max_height_jitter);
    const Eigen::Vector3d anchor(distance * std::cos(azimuth), distance * std::sin(azimuth),
                                 jitter);

    // Facing the laser: normal towards the origin, s to the viewer's right, t up; then
    // yaw about the vertical and pitch about the board's own horizontal axis.
    const Eigen::Vector3d facing = -Eigen::Vector3d(anchor.x(), anchor.y(), 0.0).normalized();
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d right = up.cross(facing);  // viewer's right seen from the laser
    Eigen::Matrix3d base;
    base << right, up, facing;
    const Eigen::Matrix3d rotation =
        Eigen::AngleAxisd(yaw, up).toRotationMatrix() * base *
        Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()).toRotationMatrix();
    RigidTransform world_from_target;
    world_from_target.rotation = rotation;
    world_from_target.translation =
        anchor - rotation.col(0) * (0.5 * target.width) - rotation.col(1) * anchor_t;

    // Above the floor, inside the depth view, crossing the scan plane (in the band).
    bool ok = true;
    for (double s : {0.0, target.width}) {
      for (double t : {0.0, target.height}) {
        const Eigen::Vector3d corner = world_from_target * Eigen::Vector3d(s, t, 0.0);
        ok = ok && corner.z() > -rig.laser_height + 0.02 &&
             Project(depth_from_world, camera, corner);
      }
    }
    double t_left = 0, t_right = 0;
    ok = ok && ScanLineHeights(world_from_target, target, &t_left, &t_right);
    const double low = target.band_bottom + 0.01, high = target.band_top - 0.01;
    ok = ok && t_left > low && t_left < high && t_right > low && t_right < high;
    if (ok) poses.push_back(world_from_target);
  }
  return poses;
}

}  // namespace lkcalib
