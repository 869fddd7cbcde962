#include "lkcalib/sensor/depth_unit.h"

#include <cmath>
#include <limits>

namespace lkcalib {

double DisparityDistortion::At(int u, int v, double d) const {
  const float b = beta[static_cast<size_t>(v) * width + u];
  if (!std::isfinite(b)) return 0.0;
  return b * std::exp(alpha0 - alpha1 * d);
}

int DisparityDistortion::KnownPixels() const {
  int known = 0;
  for (float b : beta) known += std::isfinite(b) ? 1 : 0;
  return known;
}

double DepthUnit::CorrectedDisparity(int u, int v, std::uint16_t raw) const {
  const double d = raw;
  return distortion ? d + distortion->At(u, v, d) : d;
}

double DepthUnit::Depth(int u, int v, std::uint16_t raw) const {
  if (raw >= kKinectRawInvalid) return 0.0;
  const double inverse = c1 * CorrectedDisparity(u, v, raw) + c0;
  return inverse > 0 ? 1.0 / inverse : 0.0;
}

DepthImage DepthUnit::DepthFromRaw(const DepthImage& raw, double depth_scale, bool with_map) const {
  DepthImage depth;
  depth.width = raw.width;
  depth.height = raw.height;
  depth.values.assign(raw.values.size(), 0);
  const bool map =
      with_map && distortion && distortion->width == raw.width && distortion->height == raw.height;
  for (int v = 0; v < raw.height; ++v) {
    for (int u = 0; u < raw.width; ++u) {
      const size_t i = static_cast<size_t>(v) * raw.width + u;
      const std::uint16_t d = raw.values[i];
      if (d >= kKinectRawInvalid) continue;
      const double corrected = map ? d + distortion->At(u, v, d) : d;
      const double inverse = c1 * corrected + c0;
      if (!(inverse > 0)) continue;
      const double value = std::round(1.0 / inverse / depth_scale);
      if (value >= 1 && value <= std::numeric_limits<std::uint16_t>::max())
        depth.values[i] = static_cast<std::uint16_t>(value);
    }
  }
  return depth;
}

DepthIntrinsics DepthUnit::Intrinsics(double depth_scale) const {
  DepthIntrinsics intrinsics;
  static_cast<PinholeCamera&>(intrinsics) = camera;
  intrinsics.depth_scale = depth_scale;
  intrinsics.baseline = -1.0 / (8.0 * camera.fx * c1);
  intrinsics.raw_offset = -c0 / c1;
  return intrinsics;
}

bool DepthUnit::Check(std::string* error) const {
  std::string camera_error;
  if (!camera.Check(&camera_error)) {
    *error = camera_error;
    return false;
  }
  if (!(std::isfinite(c0) && std::isfinite(c1) && c0 > 0 && c1 < 0)) {
    *error = "disparity: expected c0 > 0 and c1 < 0 (z = 1 / (c1 d + c0) falls as d grows)";
    return false;
  }
  if (distortion) {
    if (distortion->width != camera.width || distortion->height != camera.height ||
        distortion->beta.size() != static_cast<size_t>(camera.width) * camera.height) {
      *error = "disparity_distortion: expected a map of the image's size " +
               std::to_string(camera.width) + " x " + std::to_string(camera.height);
      return false;
    }
    if (!std::isfinite(distortion->alpha0) || !std::isfinite(distortion->alpha1)) {
      *error = "disparity_distortion.alpha: expected finite numbers";
      return false;
    }
  }
  return true;
}

DepthUnit DepthUnitOf(const DepthIntrinsics& intrinsics) {
  DepthUnit unit;
  unit.camera = intrinsics;
  const double eight_bf = 8.0 * intrinsics.baseline * intrinsics.fx;
  unit.c1 = -1.0 / eight_bf;
  unit.c0 = intrinsics.raw_offset / eight_bf;
  return unit;
}

DepthUnit CorrectedUnit(const DepthUnit& unit, double scale, double disparity_offset_px,
                        double baseline_focal) {
  return RescaledUnit(unit, scale, 1.0 / scale, -disparity_offset_px / baseline_focal / scale);
}

DepthUnit RescaledUnit(const DepthUnit& unit, double focal_scale, double disparity_scale,
                       double inverse_depth_offset_per_m) {
  DepthUnit corrected = unit;
  corrected.camera.fx *= focal_scale;
  corrected.camera.fy *= focal_scale;
  corrected.c1 = disparity_scale * unit.c1;
  corrected.c0 = disparity_scale * unit.c0 + inverse_depth_offset_per_m;
  corrected.sigmas = DepthUnitSigmas();
  return corrected;
}

}  // namespace lkcalib
