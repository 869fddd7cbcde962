#include "lkcalib/sensor/pinhole_camera.h"

#include <Eigen/LU>
#include <cmath>

namespace lkcalib {

namespace {

struct ModelName {
  LensDistortion model;
  const char* name;
};
constexpr ModelName kModelNames[] = {{LensDistortion::kNone, "none"},
                                     {LensDistortion::kBrownConrady, "plumb_bob"},
                                     {LensDistortion::kEquidistant, "equidistant"}};

}  // namespace

std::string ToString(LensDistortion model) {
  for (const ModelName& entry : kModelNames) {
    if (entry.model == model) return entry.name;
  }
  return "none";
}

std::optional<LensDistortion> ParseLensDistortion(const std::string& name) {
  for (const ModelName& entry : kModelNames) {
    if (name == entry.name) return entry.model;
  }
  return std::nullopt;
}

Eigen::Vector2d PinholeCamera::Distort(const Eigen::Vector2d& xy, Eigen::Matrix2d* jacobian) const {
  const double x = xy.x(), y = xy.y();
  const std::array<double, 5>& c = coefficients;
  if (distortion == LensDistortion::kBrownConrady) {
    const double k1 = c[0], k2 = c[1], p1 = c[2], p2 = c[3], k3 = c[4];
    const double r2 = x * x + y * y;
    const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double d_radial = k1 + r2 * (2 * k2 + 3 * k3 * r2);  // d radial / d r2
    if (jacobian != nullptr) {
      *jacobian << radial + 2 * x * x * d_radial + 2 * p1 * y + 6 * p2 * x,
          2 * x * y * d_radial + 2 * p1 * x + 2 * p2 * y,
          2 * x * y * d_radial + 2 * p1 * x + 2 * p2 * y,
          radial + 2 * y * y * d_radial + 6 * p1 * y + 2 * p2 * x;
    }
    return {x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x),
            y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y};
  }
  if (distortion == LensDistortion::kEquidistant) {
    const double r = std::hypot(x, y);
    if (r < 1e-12) {
      if (jacobian != nullptr) jacobian->setIdentity();
      return xy;
    }
    const double theta = std::atan(r), t2 = theta * theta;
    const double theta_d = theta * (1 + t2 * (c[0] + t2 * (c[1] + t2 * (c[2] + t2 * c[3]))));
    const double scale = theta_d / r;
    if (jacobian != nullptr) {
      // d theta_d / d r = (d theta_d / d theta) / (1 + r^2).
      const double d_theta_d =
          (1 + t2 * (3 * c[0] + t2 * (5 * c[1] + t2 * (7 * c[2] + t2 * 9 * c[3])))) / (1 + r * r);
      const double d_scale = (d_theta_d - scale) / r;  // d scale / d r
      const Eigen::Vector2d unit(x / r, y / r);
      *jacobian = scale * Eigen::Matrix2d::Identity() + d_scale * xy * unit.transpose();
    }
    return scale * xy;
  }
  if (jacobian != nullptr) jacobian->setIdentity();
  return xy;
}

std::optional<Eigen::Vector2d> PinholeCamera::Undistort(const Eigen::Vector2d& distorted) const {
  if (distortion == LensDistortion::kNone) return distorted;
  Eigen::Vector2d xy = distorted;  // the distortion is small near the centre: start there
  for (int iteration = 0; iteration < 50; ++iteration) {
    Eigen::Matrix2d jacobian;
    const Eigen::Vector2d residual = Distort(xy, &jacobian) - distorted;
    if (residual.norm() < 1e-14) return xy;
    const double det = jacobian.determinant();
    if (!(std::abs(det) > 1e-12) || !std::isfinite(det)) return std::nullopt;
    xy -= jacobian.inverse() * residual;
    if (!xy.allFinite()) return std::nullopt;
  }
  if ((Distort(xy) - distorted).norm() < 1e-10) return xy;
  return std::nullopt;
}

Eigen::Vector2d PinholeCamera::Project(const Eigen::Vector3d& point_in_camera,
                                       Eigen::Matrix<double, 2, 3>* jacobian) const {
  const double z = point_in_camera.z();
  const Eigen::Vector2d xy(point_in_camera.x() / z, point_in_camera.y() / z);
  Eigen::Matrix2d d_distorted;
  const Eigen::Vector2d distorted = Distort(xy, jacobian != nullptr ? &d_distorted : nullptr);
  if (jacobian != nullptr) {
    Eigen::Matrix<double, 2, 3> d_xy;  // d (X/Z, Y/Z) / d (X, Y, Z)
    d_xy << 1 / z, 0, -xy.x() / z, 0, 1 / z, -xy.y() / z;
    const Eigen::Matrix2d focal = Eigen::Vector2d(fx, fy).asDiagonal();
    *jacobian = focal * d_distorted * d_xy;
  }
  return {fx * distorted.x() + cx, fy * distorted.y() + cy};
}

std::optional<Eigen::Vector3d> PinholeCamera::Unproject(const Eigen::Vector2d& pixel) const {
  const std::optional<Eigen::Vector2d> xy =
      Undistort(Eigen::Vector2d((pixel.x() - cx) / fx, (pixel.y() - cy) / fy));
  if (!xy) return std::nullopt;
  return Eigen::Vector3d(xy->x(), xy->y(), 1.0);
}

bool PinholeCamera::Check(std::string* error) const {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    *error = "width/height: expected 1..16384 pixels";
    return false;
  }
  if (!(fx > 0 && fy > 0 && std::isfinite(fx) && std::isfinite(fy))) {
    *error = "fx/fy: expected finite focal lengths > 0 px";
    return false;
  }
  if (!(std::isfinite(cx) && std::isfinite(cy))) {
    *error = "cx/cy: expected a finite principal point";
    return false;
  }
  for (const double coefficient : coefficients) {
    if (!std::isfinite(coefficient)) {
      *error = "distortion: expected finite coefficients";
      return false;
    }
  }
  if (distortion == LensDistortion::kEquidistant && coefficients[4] != 0) {
    *error = "distortion: the equidistant model has 4 coefficients (k1..k4)";
    return false;
  }
  return true;
}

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

}  // namespace lkcalib
