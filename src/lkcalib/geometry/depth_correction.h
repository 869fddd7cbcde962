// A structured-light depth camera's own calibration error (a Kinect v1 unit) acting on
// planes: the closed form behind `rt-depth` (issue 10). The unit measures the disparity
//   d = b f_u / z + delta                          (px; f_u its true focal length)
// and a driver with the nominal constants turns it into z_m = b f / d and back-projects
// the pixel (u, v) with the nominal pinhole: P_m = z_m (x, y, 1), x = (u - cx) / f,
// y = (v - cy) / f. The true point of that pixel is P = z (x / s, y / s, 1) with the
// depth scale s = f_u / f (a focal-length error acts as one) and, from the first line,
//   1 / z_m = s / z + c,   c = delta / (b f)        (1/m).
// A true plane n . P = d gives 1 / z = (n_x x / s + n_y y / s + n_z) / d, hence
//   1 / z_m = (n_x x + n_y y + s n_z) / d + c,
// and since 1 / z_m = a . (x, y, 1) means a . P_m = 1, every measured point lies on the
// plane a . P_m = 1 with
//   a = (n_x / d, n_y / d, s n_z / d + c):          (measured normal a / |a|, distance 1 / |a|)
// a plane stays a plane. The correction inverts it: from the measured plane's
// a = n_m / d_m, the true plane's q = n / d is
//   q = (a_x, a_y, (a_z - c) / s),                   n = q / |q|, d = 1 / |q|.
// The principal point is taken as nominal (its error is not a depth error); fx and fy share
// the scale (a unit's focal error is the same on both axes to well under 1 %).
#pragma once

#include <cmath>

#include "lkcalib/geometry/plane.h"

namespace lkcalib {

struct DepthCorrection {
  double scale = 1.0;                // s = f_unit / f_nominal
  double disparity_offset_px = 0.0;  // delta
};

// The true plane (normal, distance) from a measured one, for any scalar type (Ceres jets in
// `rt-depth`); baseline_focal = b f of the nominal constants (m px). Returns false when the
// corrected plane is degenerate (q = 0).
template <typename T>
bool CorrectPlane(const T measured_normal[3], const T& measured_distance, const T& scale,
                  const T& disparity_offset_px, double baseline_focal, T normal[3], T* distance) {
  using std::sqrt;
  const T c = disparity_offset_px / baseline_focal;
  const T qx = measured_normal[0] / measured_distance;
  const T qy = measured_normal[1] / measured_distance;
  const T qz = (measured_normal[2] / measured_distance - c) / scale;
  const T norm = sqrt(qx * qx + qy * qy + qz * qz);
  if (!(norm > T(0))) return false;
  normal[0] = qx / norm;
  normal[1] = qy / norm;
  normal[2] = qz / norm;
  *distance = T(1) / norm;
  return true;
}

// The same on a Plane (canonical: d >= 0); baseline_focal = b fx of the nominal constants.
inline Plane CorrectPlane(const Plane& measured, const DepthCorrection& correction,
                          double baseline_focal) {
  Plane m = measured.Canonical();
  double normal[3], distance = 0.0;
  const double measured_normal[3] = {m.normal.x(), m.normal.y(), m.normal.z()};
  if (!CorrectPlane(measured_normal, m.distance, correction.scale, correction.disparity_offset_px,
                    baseline_focal, normal, &distance)) {
    return m;
  }
  return Plane{Eigen::Vector3d(normal[0], normal[1], normal[2]), distance}.Canonical();
}

// The same correction on one point the driver back-projected with the nominal constants,
// P_m = z_m (x, y, 1): the true point of that pixel is P = z (x / s, y / s, 1) with
// 1 / z = (1 / z_m - c) / s (the first lines above). False when 1 / z_m <= c (the pixel's
// corrected disparity is not positive: no finite depth), as for an invalid pixel.
inline bool CorrectPoint(const Eigen::Vector3d& measured, const DepthCorrection& correction,
                         double baseline_focal, Eigen::Vector3d* corrected) {
  const double z_m = measured.z();
  if (!(z_m > 0)) return false;
  const double inverse = (1.0 / z_m - correction.disparity_offset_px / baseline_focal);
  if (!(inverse > 0)) return false;
  const double z = correction.scale / inverse;
  const double along = z / (z_m * correction.scale);  // maps z_m x to z x / s
  *corrected = Eigen::Vector3d(measured.x() * along, measured.y() * along, z);
  return true;
}

// The forward model: how a unit with this error sees a true plane (a = (n_x / d, n_y / d,
// s n_z / d + c) above). For tests and for reasoning about what a capture can observe.
inline Plane MeasuredPlane(const Plane& truth, const DepthCorrection& unit, double baseline_focal) {
  const Plane t = truth.Canonical();
  const double c = unit.disparity_offset_px / baseline_focal;
  const Eigen::Vector3d a(t.normal.x() / t.distance, t.normal.y() / t.distance,
                          unit.scale * t.normal.z() / t.distance + c);
  return Plane{a / a.norm(), 1.0 / a.norm()}.Canonical();
}

// A correction with the nominal b f it applies to: what the fusion and the floor fit take
// to correct every depth point (CorrectPoint) before using it.
struct DepthUnitCorrection {
  DepthCorrection correction;
  double baseline_focal = 0.0;  // b f of the nominal constants (m px)
};

}  // namespace lkcalib
