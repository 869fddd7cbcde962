// Reading a rigid transform written as {R: [9 values, row-major], t: [tx, ty, tz]}, the
// form of `depth_from_laser` in ground-truth files and dataset manifests (design.md).
#pragma once

#include <string>

#include "lkcalib/geometry/rigid_transform.h"
#include "lkcalib/io/yaml_fields.h"

namespace lkcalib {

// `node` holds R and t; R must be a rotation to 1e-6. `field` names it in errors.
RigidTransform ParseTransform(const YAML::Node& node, const YamlContext& context,
                              const std::string& field);

// A file whose top level has `depth_from_laser: {R, t}`.
RigidTransform ReadDepthFromLaser(const std::string& path);

}  // namespace lkcalib
