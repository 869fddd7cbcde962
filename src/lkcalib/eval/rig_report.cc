#include "lkcalib/eval/rig_report.h"

#include <Eigen/Core>
#include <cmath>
#include <sstream>

#include "lkcalib/common/format.h"
#include "lkcalib/eval/yaml_numbers.h"

namespace lkcalib {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

std::string Transform(const RigidTransform& transform) {
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> rotation = transform.rotation;
  return "R: " + List(Eigen::Map<const Eigen::Matrix<double, 9, 1>>(rotation.data())) +
         ", t: " + List(transform.translation);
}

std::string Link(const RigLink& link) {
  const Eigen::Matrix<double, 6, 6, Eigen::RowMajor> covariance = link.covariance;
  return "{" + Transform(link.transform) + ", covariance: " +
         List(Eigen::Map<const Eigen::Matrix<double, 36, 1>>(covariance.data())) + ", std_dev: " +
         List(Eigen::Matrix<double, 6, 1>(link.covariance.diagonal().cwiseMax(0.0).cwiseSqrt())) +
         ", from: \"" + link.from + "\"}";
}

std::string Difference(const LinkDifference& d, const char* agrees) {
  return "rotation_deg: " + RoundTrip(d.rotation_deg()) +
         ", translation_mm: " + RoundTrip(d.translation_mm()) + ", delta: " + List(d.delta) +
         ", chi2: " + RoundTrip(d.chi2) + ", dof: 6, p: " + RoundTrip(d.p) + ", " + agrees + ": " +
         (d.agrees ? "true" : "false");
}

// "0.12 deg, 2.3 mm" of a covariance's rotation and translation 1-sigma (root of the
// traces).
std::string Sigmas(const Matrix6d& covariance) {
  return Fixed(std::sqrt(std::max(covariance.topLeftCorner<3, 3>().trace(), 0.0)) * kRadToDeg, 3) +
         " deg, " +
         Fixed(1e3 * std::sqrt(std::max(covariance.bottomRightCorner<3, 3>().trace(), 0.0)), 1) +
         " mm";
}

}  // namespace

std::string FormatRigYaml(const RigSolution& s, const std::string& depth_file,
                          const std::string& color_file) {
  std::ostringstream out;
  out << "format: " << kRigFormat << "\n";
  out << "depth_correspondences: \"" << YamlEscape(depth_file) << "\"\n";
  out << "color_correspondences: \"" << YamlEscape(color_file) << "\"\n";
  out << "# The joint estimate, each the child's pose in the parent (p_parent = R p_child + t).\n";
  for (int k = 0; k < 3; ++k)
    out << kRigLinkNames[k] << ": {" << Transform(s.joint[k].transform) << "}\n";
  out << "covariance_order: [rx, ry, rz, tx, ty, tz]   # rotation vector in the parent's "
         "frame (rad), t (m)\n";
  out << "links:\n";
  for (int k = 0; k < 3; ++k) {
    out << "  " << kRigLinkNames[k] << ":\n";
    out << "    joint: " << Link(s.joint[k]) << "\n";
    out << "    separate: " << Link(s.separate[k]) << "\n";
  }
  out << "sigmas:   # each block's, from its separate fit\n";
  out << "  laser_on_depth_planes_m: " << RoundTrip(s.laser_depth_sigma) << "\n";
  out << "  laser_on_color_planes_m: " << RoundTrip(s.laser_camera_sigma) << "\n";
  out << "  plane_pair_normal: " << RoundTrip(s.normal_sigma) << "   # per component\n";
  out << "  plane_pair_distance_m: " << RoundTrip(s.distance_sigma) << "\n";
  out << "  depth_plane_normal: " << RoundTrip(s.depth_normal_sigma)
      << "   # the depth planes' own part\n";
  out << "  depth_plane_distance_m: " << RoundTrip(s.depth_distance_sigma) << "\n";
  out << "poses: {depth: " << s.depth_poses << ", color: " << s.color_poses
      << ", both: " << s.poses.size() << "}\n";
  out << "iterations: " << s.iterations << "\n";
  out << "# camera_from_laser measured against camera_from_depth * depth_from_laser\n";
  out << "loop: {" << Difference(s.loop, "closes") << "}\n";
  out << "given:";
  if (s.given.empty()) out << " []";
  out << "\n";
  for (const GivenLinkTest& test : s.given) {
    out << "  - link: " << kRigLinkNames[test.given.link] << "\n";
    out << "    file: \"" << YamlEscape(test.given.source) << "\"\n";
    out << "    " << kRigLinkNames[test.given.link] << ": {" << Transform(test.given.transform)
        << "}\n";
    out << "    against_its_data: {" << Difference(test.against_data, "agrees") << "}\n";
    out << "    loop_with_it: {" << Difference(test.loop_with_it, "closes") << "}\n";
  }
  out << "rejected:";
  if (s.rejected.empty()) out << " []";
  out << "   # poses whose depth and colour planes disagree, left out of every block\n";
  for (const RigRejectedPose& pose : s.rejected) {
    out << "  - {id: " << pose.id << ", angle_deg: " << RoundTrip(pose.angle * kRadToDeg)
        << ", distance_mm: " << RoundTrip(1e3 * pose.distance)
        << ", robust_z: " << RoundTrip(pose.z) << "}\n";
  }
  out << "pose_checks:   # residual / its sigma at the joint estimate; above 3 the pose "
         "disagrees\n";
  for (const RigPoseCheck& pose : s.poses) {
    out << "  - {id: " << pose.id << ", laser_on_depth_plane: " << RoundTrip(pose.laser_depth)
        << ", laser_on_color_plane: " << RoundTrip(pose.laser_camera)
        << ", plane_pair_normal: " << RoundTrip(pose.normal)
        << ", plane_pair_distance: " << RoundTrip(pose.distance) << "}\n";
  }
  out << "verdict: \"" << YamlEscape(s.verdict) << "\"\n";
  return out.str();
}

std::string FormatRigReport(const RigSolution& s) {
  std::ostringstream out;
  out << "rig: " << s.depth_poses << " depth poses, " << s.color_poses << " colour poses, "
      << s.poses.size() << " in both\n";
  for (const RigRejectedPose& pose : s.rejected) {
    out << "  pose " << pose.id << " left out: its depth and colour planes disagree by "
        << Fixed(pose.angle * kRadToDeg, 2) << " deg / " << Fixed(1e3 * pose.distance, 1) << " mm ("
        << Fixed(pose.z, 1) << " robust sigmas)\n";
  }
  for (int k = 0; k < 3; ++k) {
    out << "  " << kRigLinkNames[k] << ": 1-sigma " << Sigmas(s.joint[k].covariance) << " jointly; "
        << Sigmas(s.separate[k].covariance) << " from " << s.separate[k].from << "\n";
  }
  out << "  loop: " << Fixed(s.loop.rotation_deg(), 3) << " deg, "
      << Fixed(s.loop.translation_mm(), 1) << " mm, chi2 " << Fixed(s.loop.chi2, 1) << " on 6, "
      << PValueText(s.loop.p) << "\n";
  for (const GivenLinkTest& test : s.given) {
    out << "  given " << kRigLinkNames[test.given.link] << " (" << test.given.source
        << "): " << Fixed(test.against_data.rotation_deg(), 3) << " deg, "
        << Fixed(test.against_data.translation_mm(), 1) << " mm from its data, "
        << PValueText(test.against_data.p) << (test.against_data.agrees ? "" : ": off") << "\n";
  }
  for (const RigPoseCheck& pose : s.poses) {
    if (pose.Worst() <= 3.0) continue;
    out << "  pose " << pose.id << " disagrees (residual / sigma): laser on the depth plane "
        << Fixed(pose.laser_depth, 1) << ", laser on the colour plane "
        << Fixed(pose.laser_camera, 1) << ", plane pair normal " << Fixed(pose.normal, 1)
        << ", distance " << Fixed(pose.distance, 1) << "\n";
  }
  out << s.verdict << "\n";
  return out.str();
}

}  // namespace lkcalib
