#include <cmath>

#include "lkcalib/sensor/depth_image.h"

namespace lkcalib {

const std::vector<Eigen::Vector2d>& UndistortedRays(const PinholeCamera& camera) {
  thread_local PinholeCamera cached;
  thread_local std::vector<Eigen::Vector2d> rays;
  const bool same = !rays.empty() && cached.width == camera.width &&
                    cached.height == camera.height && cached.fx == camera.fx &&
                    cached.fy == camera.fy && cached.cx == camera.cx && cached.cy == camera.cy &&
                    cached.distortion == camera.distortion &&
                    cached.coefficients == camera.coefficients;
  if (same) return rays;
  cached = camera;
  rays.assign(static_cast<size_t>(camera.width) * camera.height, Eigen::Vector2d(NAN, NAN));
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const std::optional<Eigen::Vector3d> ray = camera.Unproject(Eigen::Vector2d(u, v));
      if (ray) rays[static_cast<size_t>(v) * camera.width + u] = ray->head<2>();
    }
  }
  return rays;
}

bool RegionOfInterest::Contains(double u, double v) const {
  if (box) return u >= (*box)[0] && u <= (*box)[2] && v >= (*box)[1] && v <= (*box)[3];
  bool inside = false;  // even-odd rule
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const auto& a = polygon[i];
    const auto& b = polygon[j];
    if ((a[1] > v) != (b[1] > v) && u < (b[0] - a[0]) * (v - a[1]) / (b[1] - a[1]) + a[0])
      inside = !inside;
  }
  return inside;
}

}  // namespace lkcalib
