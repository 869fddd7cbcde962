// A structured-light depth camera's own calibration, as Herrera, Kannala & Heikkilä model a
// Kinect v1 ("Joint depth and color camera calibration with distortion correction", IEEE
// TPAMI 34(10), 2012, Section 3.2 and their toolbox's disparity2depth.m and
// undistort_disparity.m):
//   the IR image's pinhole and lens distortion (Brown-Conrady, sensor/pinhole_camera.h);
//   disparity to depth, their Eq. (3):   z = 1 / (c1 d_k + c0)          (d_k in raw units)
//   the per-pixel disparity distortion, their Eq. (5), with its decay:
//                                        d_k = d + beta(u, v) exp(alpha0 - alpha1 d)
// d is the raw 11-bit value libfreenect returns (2047: no reading). The correction is
// applied before the disparity-to-depth map, as the toolbox applies it.
//
// lkcalib's older constants are one such unit without a map: a stream's raw_offset and
// baseline (z = 8 fx b / (raw_offset - d)) are c1 = -1 / (8 fx b), c0 = raw_offset / (8 fx b),
// and rt-depth's correction (geometry/depth_correction.h: focal scale s, disparity offset
// delta in px) is a unit with fx, fy times s and 1/z = ((c1 d + c0) - delta / (b fx)) / s.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lkcalib/sensor/depth_image.h"
#include "lkcalib/sensor/pinhole_camera.h"

namespace lkcalib {

inline constexpr std::uint16_t kKinectRawInvalid = 2047;

// The per-pixel disparity distortion of Eq. (5). `beta` is row-major width x height of the
// depth image, raw units; NaN where the map is unknown (a pixel the calibration never saw:
// no correction there).
struct DisparityDistortion {
  int width = 0, height = 0;
  std::vector<float> beta;
  double alpha0 = 0.0, alpha1 = 0.0;  // the decay exp(alpha0 - alpha1 d)
  // The correction at (u, v) for raw d; 0 where beta is unknown.
  double At(int u, int v, double d) const;
  int KnownPixels() const;
};

// 1-sigma of the parameters, where the calibration that made the unit stated them (the
// toolbox's err_* keys are 3 sigma; rt-depth's jackknife); empty: not stated.
struct DepthUnitSigmas {
  std::optional<double> fx, fy, cx, cy, c0, c1;
};

struct DepthUnit {
  PinholeCamera camera;                           // the IR image: size, K, lens distortion
  double c0 = 0.0, c1 = 0.0;                      // z = 1 / (c1 d_k + c0), m^-1 and m^-1 per raw
  std::optional<DisparityDistortion> distortion;  // Eq. (5); none: d_k = d
  DepthUnitSigmas sigmas;
  std::string source;  // what made it (free text)

  // The corrected disparity d_k of raw d at (u, v) (d itself without a map).
  double CorrectedDisparity(int u, int v, std::uint16_t raw) const;
  // Depth (m) of raw d at (u, v); 0 for 2047, or where 1 / z is not positive.
  double Depth(int u, int v, std::uint16_t raw) const;
  // The raw value whose depth is z at (u, v) without the map (the inverse of Eq. 3):
  // d = (1 / z - c0) / c1.
  double RawOf(double z) const { return (1.0 / z - c0) / c1; }
  // A raw frame to depth values of `depth_scale` metres (rounded; 0 = invalid or beyond
  // what 16 bits hold), `with_map` false: the map left out.
  DepthImage DepthFromRaw(const DepthImage& raw, double depth_scale, bool with_map = true) const;
  // The constants a dataset's depth stream states (fx, fy, cx, cy, distortion, baseline and
  // raw_offset: the baseline is b = -1 / (8 fx c1), the offset -c0 / c1).
  DepthIntrinsics Intrinsics(double depth_scale) const;
  // Finite positive focal lengths, c1 < 0 (depth falls as disparity grows), c0 > 0, a map of
  // the image's size with finite alphas; `error` says which is not.
  bool Check(std::string* error) const;
};

// The unit of a dataset's older constants (c0, c1 from raw_offset and b fx, no map).
DepthUnit DepthUnitOf(const DepthIntrinsics& intrinsics);

// The unit after rt-depth's correction (scale s, offset delta in px) estimated against the
// nominal b fx `baseline_focal` (m px): fx, fy times s, c1 / s and (c0 - delta / (b fx)) / s;
// the map, if any, kept.
DepthUnit CorrectedUnit(const DepthUnit& unit, double scale, double disparity_offset_px,
                        double baseline_focal);

// The unit whose depth is 1/z = alpha / z_unit + beta on rays through fx, fy times s (calib/
// depth_unit_registration.h): fx, fy times s, c1' = alpha c1, c0' = alpha c0 + beta; the map
// kept. rt-depth's correction is alpha = 1 / s, beta = -delta / (b fx s).
DepthUnit RescaledUnit(const DepthUnit& unit, double focal_scale, double disparity_scale,
                       double inverse_depth_offset_per_m);

}  // namespace lkcalib
