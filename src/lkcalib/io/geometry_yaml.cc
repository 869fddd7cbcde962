#include "lkcalib/io/geometry_yaml.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "lkcalib/common/format.h"

namespace lkcalib {

RigidTransform ParseTransform(const YAML::Node& node, const YamlContext& context,
                              const std::string& field) {
  const std::string prefix = field.empty() ? "" : field + ".";  // "" : R and t at the top
  const std::vector<double> r =
      context.FiniteVector(context.Require(node, field, "R"), prefix + "R", 9);
  const std::vector<double> t =
      context.FiniteVector(context.Require(node, field, "t"), prefix + "t", 3);
  RigidTransform transform;
  transform.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data());
  transform.translation = Eigen::Vector3d(t[0], t[1], t[2]);
  const double orthogonality =
      (transform.rotation.transpose() * transform.rotation - Eigen::Matrix3d::Identity()).norm();
  if (orthogonality > 1e-6 || transform.rotation.determinant() < 0.0) {
    std::ostringstream message;
    message << "expected a rotation matrix (R^T R = I to 1e-6, det +1), got |R^T R - I| = "
            << orthogonality << ", det " << transform.rotation.determinant();
    context.Fail(prefix + "R", message.str());
  }
  return transform;
}

std::string FormatTransform(const RigidTransform& transform) {
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> r = transform.rotation;
  const Eigen::Vector3d& t = transform.translation;
  std::string text = "{R: [";
  for (int i = 0; i < 9; ++i) text += (i ? ", " : "") + RoundTrip(r.data()[i]);
  return text + "], t: [" + RoundTrip(t.x()) + ", " + RoundTrip(t.y()) + ", " + RoundTrip(t.z()) +
         "]}";
}

Plane ParsePlane(const YAML::Node& node, const YamlContext& context, const std::string& field) {
  const std::vector<double> n =
      context.FiniteVector(context.Require(node, field, "normal"), field + ".normal", 3);
  const double d =
      context.FiniteDouble(context.Require(node, field, "distance"), field + ".distance");
  const Eigen::Vector3d normal(n[0], n[1], n[2]);
  if (std::abs(normal.norm() - 1.0) > kNormalTolerance) {
    std::ostringstream message;
    message << "expected a unit vector (|n| within " << kNormalTolerance
            << " of 1), got |n| = " << normal.norm();
    context.Fail(field + ".normal", message.str());
  }
  return Plane{normal, d}.Canonical();
}

std::string FormatPlane(const Plane& plane) {
  const Eigen::Vector3d& n = plane.normal;
  return "{normal: [" + RoundTrip(n.x()) + ", " + RoundTrip(n.y()) + ", " + RoundTrip(n.z()) +
         "], distance: " + RoundTrip(plane.distance) + "}";
}

RigidTransform ReadDepthFromLaser(const std::string& path) {
  return ReadNamedTransform(path, "depth_from_laser");
}

RigidTransform ReadNamedTransform(const std::string& path, const std::string& name) {
  const YAML::Node root = LoadYamlFile(path);
  const YamlContext context(path, "");
  return ParseTransform(context.Require(root, "", name), context, name);
}

void ParseLensDistortionKeys(const YAML::Node& node, const YamlContext& context,
                             const std::string& field, PinholeCamera* camera) {
  if (!node["distortion"]) return;
  const std::string name = context.String(node["distortion"], field + ".distortion");
  const std::optional<LensDistortion> model = ParseLensDistortion(name);
  if (!model)
    context.Fail(field + ".distortion",
                 "expected none, plumb_bob or equidistant, got '" + name + "'");
  camera->distortion = *model;
  const int count = CoefficientCount(*model);
  if (count > 0) {
    const std::vector<double> c = context.FiniteVector(context.Require(node, field, "coefficients"),
                                                       field + ".coefficients", count);
    std::copy(c.begin(), c.end(), camera->coefficients.begin());
  }
}

std::string FormatLensDistortionKeys(const PinholeCamera& camera) {
  std::string out = ", distortion: " + ToString(camera.distortion);
  const int count = CoefficientCount(camera.distortion);
  if (count > 0) {
    out += ", coefficients: [";
    for (int k = 0; k < count; ++k) out += (k ? ", " : "") + RoundTrip(camera.coefficients[k]);
    out += "]";
  }
  return out;
}

}  // namespace lkcalib
