// A depth camera's unit calibrated against a colour camera on the boards both saw, without a
// laser: the colour camera's board planes are metric (the board's squares), so the pairs
// (colour plane, depth plane) determine camera_from_depth and the depth camera's own depth
// model together, the idea of Herrera, Kannala & Heikkila's toolbox ("Joint depth and color
// camera calibration with distortion correction", IEEE TPAMI 34(10), 2012, Sec. 4).
//
// The unit that made the depth planes measured 1/z_m = c1 d + c0 and back-projected pixel
// (u, v) on the ray (x_m, y_m, 1). The true unit has 1/z = alpha / z_m + beta (c1' = alpha c1,
// c0' = alpha c0 + beta, the map of Eq. 5 unchanged) and the ray (x_m / s, y_m / s, 1)
// (fx' = s fx, fy' = s fy). A true plane n . P = d is then measured as a . P_m = 1 with
//   q = n / d = (s alpha a_x, s alpha a_y, alpha a_z + beta),
// so a measured plane stays a plane (the derivation of geometry/depth_correction.h, which is
// the case alpha = 1 / s, beta = -delta / (b f s): rt-depth's focal scale and disparity offset).
//
// Each pose's residual, in the colour camera's frame, with (n, d) the corrected depth plane and
// e1, e2 orthonormal to the colour plane's normal n_b:
//   r = (e1 . R n, e2 . R n, d + (R n) . t - d_b)
// weighted by the inverse of its covariance, the depth plane's (from its fit,
// extraction/depth_plane.h, PlaneFitCovariance) and the colour plane's (from the board's pose,
// vision/board_pose.h) carried through r to first order, times one variance factor
// chi2 / (3 m - p) that the pairs estimate (the planes' stated covariances are right up to a
// factor common to the capture; a depth camera's correlated noise makes its fit's too small).
// Without both planes' covariances every pose weighs the same, (s_n, s_n, s_d) estimated from
// the residuals as calib/plane_registration.h does. Levenberg-Marquardt on (w, t, s, alpha,
// beta), rotation steps as left perturbations R = exp([w]x) R; the covariance is the variance
// factor times (J^T W J)^-1.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "lkcalib/geometry/plane.h"
#include "lkcalib/geometry/rigid_transform.h"

namespace lkcalib {

struct UnitCorrection {
  double focal_scale = 1.0;           // s
  double disparity_scale = 1.0;       // alpha
  double inverse_depth_offset = 0.0;  // beta, 1/m
  // The true plane of a measured one (canonical; the measured plane as it is when q = 0).
  // The unit it makes: sensor/depth_unit.h, RescaledUnit.
  Plane Apply(const Plane& measured) const;
  // rt-depth's parameters (geometry/depth_correction.h) against the nominal b fx: the focal
  // scale s and delta = -beta s b f (exact only when alpha = 1 / s).
  double DisparityOffsetPx(double baseline_focal) const {
    return -inverse_depth_offset * focal_scale * baseline_focal;
  }
};

// Which of the unit's parameters the pairs estimate with camera_from_depth.
enum class UnitModel {
  kNone,     // the unit as it is: camera_from_depth alone
  kRtDepth,  // rt-depth's two: s and beta, alpha = 1 / s
  kFree,     // s, alpha and beta: the focal length and the disparity-to-depth line apart
};
// "none", "rt-depth", "free"; false for another name.
bool ParseUnitModel(const std::string& name, UnitModel* model);
const char* UnitModelName(UnitModel model);

struct UnitPlanePair {
  int id = 0;
  Plane depth;  // in the depth camera's frame, as the unit measured it
  std::optional<Eigen::Matrix4d> depth_covariance;
  Plane color;  // in the colour camera's frame
  std::optional<Eigen::Matrix4d> color_covariance;
};

struct UnitRegistrationOptions {
  UnitModel model = UnitModel::kRtDepth;
  double min_normal_spread_deg = 2.5;  // as calib/plane_registration.h
  // The pose furthest from a robust fit (Cauchy weights) is left out when its residual
  // against a least-squares fit of the others, z^2 = r^T C^-1 r with C its planes' covariance
  // times the others' variance factor plus their estimate's carried to it, has z^2 / 3 beyond
  // F(3, their dof) at this level over the number of poses (Bonferroni: a capture without a bad
  // pose loses one with at most this probability); then the next, at most a quarter of them.
  double pose_significance = 0.01;
  // The unit is refused as undetermined when a parameter's 1-sigma exceeds this (s and alpha
  // relative, beta in 1/m).
  double max_unit_sigma = 0.05;
};

// One pose at the estimate: the angle between R n and n_b (rad), the distance residual (m),
// and sqrt(r^T W r / variance factor); a rejected one's against the fit of the others.
struct UnitPairCheck {
  int id = 0;
  double angle = 0.0;
  double distance = 0.0;
  double z = 0.0;
  double p = 1.0;  // a rejected one's: of z^2 / 3 on F(3, the others' dof)
};

struct UnitRegistration {
  RigidTransform camera_from_depth;
  UnitCorrection correction;
  UnitModel model = UnitModel::kRtDepth;
  // Of (rotation vector in the colour frame, t, s, alpha, beta); a parameter the model does
  // not estimate has zero rows (alpha's is s's carried through alpha = 1 / s for kRtDepth).
  Eigen::Matrix<double, 9, 9> covariance = Eigen::Matrix<double, 9, 9>::Zero();
  bool weighted = false;         // every pose carried both planes' covariances
  double variance_factor = 1.0;  // weighted: chi2 / dof, what the stated covariances miss
  double normal_sigma = 0.0;     // unweighted: s_n, s_d from the residuals
  double distance_sigma = 0.0;
  int dof = 0;  // 3 m - p
  int iterations = 0;
  std::vector<UnitPairCheck> poses;     // kept
  std::vector<UnitPairCheck> rejected;  // in the order they were left out
};

// InputError naming `source` when the pairs cannot determine what the model asks.
UnitRegistration RegisterDepthUnit(std::vector<UnitPlanePair> pairs,
                                   const UnitRegistrationOptions& options,
                                   const std::string& source);

}  // namespace lkcalib
