#include "lkcalib/eval/metrics.h"

#include <cmath>
#include <limits>

#include "lkcalib/geometry/laser_plane_distance.h"

namespace lkcalib {

std::vector<PointError> ComputePointErrors(const std::vector<PoseObservation>& observations,
                                           const RigidTransform& depth_from_laser) {
  std::vector<PointError> errors;
  errors.reserve(CountPoints(observations));
  for (const PoseObservation& pose : observations) {
    for (size_t i = 0; i < pose.points_in_laser.size(); ++i) {
      PointError error;
      error.pose_id = pose.id;
      error.point_index = static_cast<int>(i);
      const Eigen::Vector2d& point = pose.points_in_laser[i];
      error.orthogonal = OrthogonalDistance<double>(
          depth_from_laser.rotation, depth_from_laser.translation, pose.plane_in_camera.normal,
          pose.plane_in_camera.distance, point);
      if (!BeamDistance<double>(depth_from_laser.rotation, depth_from_laser.translation,
                                pose.plane_in_camera.normal, pose.plane_in_camera.distance, point,
                                &error.beam)) {
        error.beam = std::numeric_limits<double>::infinity();
      }
      errors.push_back(error);
    }
  }
  return errors;
}

std::vector<PoseRms> ComputePoseRms(const std::vector<PoseObservation>& observations,
                                    const RigidTransform& depth_from_laser) {
  std::vector<PoseRms> rms;
  rms.reserve(observations.size());
  for (const PoseObservation& pose : observations) {
    PoseRms pose_rms = ComputeOverallRms({pose}, depth_from_laser);
    pose_rms.pose_id = pose.id;
    rms.push_back(pose_rms);
  }
  return rms;
}

PoseRms ComputeOverallRms(const std::vector<PoseObservation>& observations,
                          const RigidTransform& depth_from_laser) {
  PoseRms rms;
  const std::vector<PointError> errors = ComputePointErrors(observations, depth_from_laser);
  for (const PointError& error : errors) {
    rms.orthogonal += error.orthogonal * error.orthogonal;
    rms.beam += error.beam * error.beam;
  }
  if (!errors.empty()) {
    rms.orthogonal = std::sqrt(rms.orthogonal / static_cast<double>(errors.size()));
    rms.beam = std::sqrt(rms.beam / static_cast<double>(errors.size()));
  }
  return rms;
}

}  // namespace lkcalib
