// The YAML forms of the geometry every lkcalib file shares, read and written in one
// place: a rigid transform {R: [9 values, row-major], t: [tx, ty, tz]} (docs/design.md; the
// `depth_from_laser` of ground-truth files and dataset manifests) and a plane
// {normal: [nx, ny, nz], distance: d} (n . p = d); and a camera block's lens distortion keys
// `distortion: plumb_bob, coefficients: [...]` (camera_info's names, sensor/pinhole_camera.h).
#pragma once

#include <string>

#include "lkcalib/geometry/plane.h"
#include "lkcalib/geometry/rigid_transform.h"
#include "lkcalib/io/yaml_fields.h"
#include "lkcalib/sensor/pinhole_camera.h"

namespace lkcalib {

// |n| must be within this of 1 in a file; it is then normalised exactly.
inline constexpr double kNormalTolerance = 1e-3;

// `node` holds R and t; R must be a rotation to 1e-6. `field` names it in errors.
RigidTransform ParseTransform(const YAML::Node& node, const YamlContext& context,
                              const std::string& field);
// Flow style, every number round-trips: {R: [...], t: [...]}.
std::string FormatTransform(const RigidTransform& transform);

// `node` holds normal and distance; returned canonical (|n| = 1, d >= 0).
Plane ParsePlane(const YAML::Node& node, const YamlContext& context, const std::string& field);
// Flow style, every number round-trips: {normal: [...], distance: d}.
std::string FormatPlane(const Plane& plane);

// `node`'s `distortion` (none, plumb_bob, equidistant) and its `coefficients` into `camera`;
// nothing when `distortion` is absent. Errors name `field.distortion`, `field.coefficients`.
void ParseLensDistortionKeys(const YAML::Node& node, const YamlContext& context,
                             const std::string& field, PinholeCamera* camera);
// `, distortion: NAME` and, when the model has any, `, coefficients: [...]` (round-trip).
std::string FormatLensDistortionKeys(const PinholeCamera& camera);

// A file whose top level has `depth_from_laser: {R, t}`.
RigidTransform ReadDepthFromLaser(const std::string& path);
// A file whose top level has `<name>: {R, t}`, e.g. camera_from_laser.
RigidTransform ReadNamedTransform(const std::string& path, const std::string& name);

}  // namespace lkcalib
