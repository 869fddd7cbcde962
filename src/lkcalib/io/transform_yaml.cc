#include "lkcalib/io/transform_yaml.h"

#include <cmath>
#include <sstream>

namespace lkcalib {

RigidTransform ParseTransform(const YAML::Node& node, const YamlContext& context,
                              const std::string& field) {
  const std::vector<double> r =
      context.FiniteVector(context.Require(node, field, "R"), field + ".R", 9);
  const std::vector<double> t =
      context.FiniteVector(context.Require(node, field, "t"), field + ".t", 3);
  RigidTransform transform;
  transform.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data());
  transform.translation = Eigen::Vector3d(t[0], t[1], t[2]);
  const double orthogonality =
      (transform.rotation.transpose() * transform.rotation - Eigen::Matrix3d::Identity()).norm();
  if (orthogonality > 1e-6 || transform.rotation.determinant() < 0.0) {
    std::ostringstream message;
    message << "expected a rotation matrix (R^T R = I to 1e-6, det +1), got |R^T R - I| = "
            << orthogonality << ", det " << transform.rotation.determinant();
    context.Fail(field + ".R", message.str());
  }
  return transform;
}

RigidTransform ReadDepthFromLaser(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  const YamlContext context(path, "");
  return ParseTransform(context.Require(root, "", "depth_from_laser"), context, "depth_from_laser");
}

}  // namespace lkcalib
