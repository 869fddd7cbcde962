// One rig: a 2-D laser, a depth camera and a colour camera calibrated together from the
// same board poses. Three blocks of data each give one link on their own:
//   A  the laser points on the depth planes   -> depth_from_laser   (rt, the paper's Eq. 8)
//   B  the laser points on the colour planes  -> camera_from_laser  (rt; Zhang & Pless 2004)
//   C  the boards' planes seen by both        -> camera_from_depth  (calib/plane_registration.h)
// The joint estimate has x = (depth_from_laser, camera_from_depth), camera_from_laser =
// camera_from_depth * depth_from_laser, from the three blocks with every measurement counted
// once: the board planes of the poses seen by both cameras as nuisance unknowns, each
// block weighted by the sigmas its own separate fit shows (calib/rig_joint.h).
//
// The loop: camera_from_laser from B against camera_from_depth (C) * depth_from_laser (A),
// delta = (log(R_ca R_b^T), t_ca - t_b), with the covariance of the three separate links
// to first order, taken as independent (A and B share the laser points, whose noise then
// partly cancels in delta: the stated covariance is if anything too large), and
// chi2 = delta^T S^-1 delta on 6 degrees of freedom. One loop of three links says whether
// they agree, not which one is off. A link given from elsewhere (a factory calibration, an
// earlier file) is tested against its own block's estimate the same way, and the loop is
// closed again with it in place of that link: that names a given link that is off.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "lkcalib/calib/solver.h"
#include "lkcalib/correspondences/pose_observation.h"
#include "lkcalib/geometry/rigid_transform.h"

namespace lkcalib {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// The three links, in this order everywhere.
enum RigLinkIndex { kDepthFromLaser = 0, kCameraFromDepth = 1, kCameraFromLaser = 2 };
inline constexpr const char* kRigLinkNames[3] = {"depth_from_laser", "camera_from_depth",
                                                 "camera_from_laser"};

struct RigOptions {
  SolverOptions solver;                // rt's, for blocks A and B
  double min_normal_spread_deg = 2.5;  // each block's observability (calib/observability.h)
  double significance = 0.01;          // a loop or a test below this p does not agree
  // A pose whose two planes disagree by more than this many robust sigmas of the pairs'
  // (calib/rig.cc, WorstPair) is left out of every block, worst first, at most a quarter of
  // the poses: one camera saw its board wrong (a depth plane with the floor in it, a board
  // pose from a blurred image), and its error is not the others'.
  double max_pair_z = 4.0;
  std::string depth_source;  // the files, for messages
  std::string color_source;
};

struct RigLink {
  RigidTransform transform;
  Matrix6d covariance = Matrix6d::Zero();  // of (rotation vector in the parent frame, t)
  std::string from;                        // what gave it, in prose
};

// a - b for two transforms of the same link: (log(R_a R_b^T), t_a - t_b), with the
// covariance it is judged by.
struct LinkDifference {
  Vector6d delta = Vector6d::Zero();
  Matrix6d covariance = Matrix6d::Zero();
  double chi2 = 0.0;
  double p = 1.0;  // of chi2 on 6 degrees of freedom
  bool agrees = true;
  double rotation_deg() const;
  double translation_mm() const;
};

struct GivenLink {
  RigLinkIndex link = kCameraFromDepth;
  RigidTransform transform;
  std::string source;  // the file
  // What its file states of its own uncertainty (the Kinect toolbox's err_dR, err_dt);
  // zero: taken as exact. Added to the estimate's when the two are compared.
  Matrix6d covariance = Matrix6d::Zero();
};

// a - b with `covariance` (of the difference): chi2 on 6 degrees of freedom, p, and whether p
// is at least `significance`.
LinkDifference CompareLinks(const RigidTransform& a, const RigidTransform& b,
                            const Matrix6d& covariance, double significance);

struct GivenLinkTest {
  GivenLink given;
  LinkDifference against_data;  // given - its block's separate estimate
  LinkDifference loop_with_it;  // the loop closed with the given link in its place
};

// A pose in both cameras, at the joint estimate: each block's residual over its sigma
// (rms over the pose's laser points for A and B; the normals' angle over sqrt(2) s_n; |r_d|
// over s_d). Above 3 the pose disagrees with that link.
struct RigPoseCheck {
  int id = 0;
  double laser_depth = 0.0;
  double laser_camera = 0.0;
  double normal = 0.0;
  double distance = 0.0;
  double Worst() const;
};

// A pose left out because its depth and colour planes disagree.
struct RigRejectedPose {
  int id = 0;
  double angle = 0.0;     // rad, between the mapped depth normal and the colour normal
  double distance = 0.0;  // m, |r_d|
  double z = 0.0;         // in robust sigmas of the pairs'
};

struct RigSolution {
  RigLink joint[3];
  RigLink separate[3];
  double laser_depth_sigma = 0.0;   // s_A, m
  double laser_camera_sigma = 0.0;  // s_B, m
  double normal_sigma = 0.0;        // s_n
  double distance_sigma = 0.0;      // s_d, m
  double depth_normal_sigma = 0.0;  // the depth planes' own part of s_n, s_d
  double depth_distance_sigma = 0.0;
  int depth_poses = 0;
  int color_poses = 0;
  int iterations = 0;  // of the joint Levenberg-Marquardt
  LinkDifference loop;
  std::vector<GivenLinkTest> given;
  std::vector<RigRejectedPose> rejected;  // in the order they were left out
  std::vector<RigPoseCheck> poses;        // the poses in both cameras that were kept
  std::string verdict;                    // one sentence: the loop closes, or what is off
};

// `depth` with planes in the depth frame, `color` in the colour camera's (each pose's id
// pairs them). InputError naming the file when a block cannot determine its link.
RigSolution SolveRig(const std::vector<PoseObservation>& depth,
                     const std::vector<PoseObservation>& color, const std::vector<GivenLink>& given,
                     const RigOptions& options);

}  // namespace lkcalib
