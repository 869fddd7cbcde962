#include "lkcalib/io/prior_file.h"

#include <cmath>

#include "lkcalib/io/geometry_yaml.h"
#include "lkcalib/io/read_file.h"
#include "lkcalib/io/yaml_section.h"

namespace lkcalib {

namespace {

struct PriorFields {
  std::string format, parent_frame, child_frame = "laser", source;
  std::vector<double> sigma_t_m, sigma_rot_deg;
};

const YamlFieldTable<PriorFields> kPriorFields = {
    {"format", &PriorFields::format, "lkcalib-prior/1", 0, 0, kRequired},
    {"parent_frame", &PriorFields::parent_frame, "depth or camera"},
    {"child_frame", &PriorFields::child_frame, "laser"},
    {"source", &PriorFields::source, "where the nominal transform comes from"},
    {"sigma_t_m", &PriorFields::sigma_t_m, "1-sigma along the parent's x y z (m)", 1e-9, 1e3,
     kRequired},
    {"sigma_rot_deg", &PriorFields::sigma_rot_deg, "1-sigma about the parent's x y z (deg)", 1e-9,
     1e4, kRequired},
};

}  // namespace

PriorFile ParsePriorFile(const std::string& text, const std::string& path) {
  const YAML::Node root = LoadYamlMap(text, path, "a prior file (lkcalib-prior/1)");
  const YamlContext context(path, "");
  YAML::Node resolved(YAML::NodeType::Map);
  const YamlSection top(root, context, "", KeysOf(kPriorFields, {"R", "t"}), resolved);
  PriorFields fields;
  top.Read(kPriorFields, &fields);
  if (fields.format != "lkcalib-prior/1")
    context.Fail("format", "expected 'lkcalib-prior/1', got '" + fields.format + "'");
  if (!fields.parent_frame.empty() && fields.parent_frame != "depth" &&
      fields.parent_frame != "camera")
    context.Fail("parent_frame", "expected depth or camera, got '" + fields.parent_frame + "'");
  if (fields.child_frame != "laser")
    context.Fail("child_frame", "expected laser, got '" + fields.child_frame + "'");
  for (const auto& [key, values] :
       {std::pair{"sigma_t_m", &fields.sigma_t_m}, {"sigma_rot_deg", &fields.sigma_rot_deg}}) {
    if (values->size() != 3)
      context.Fail(key, "expected 3 values (x, y, z), got " + std::to_string(values->size()));
  }
  PriorFile file;
  file.prior.parent_from_child = ParseTransform(root, context, "");
  file.prior.sigma_translation =
      Eigen::Vector3d(fields.sigma_t_m[0], fields.sigma_t_m[1], fields.sigma_t_m[2]);
  file.prior.sigma_rotation =
      Eigen::Vector3d(fields.sigma_rot_deg[0], fields.sigma_rot_deg[1], fields.sigma_rot_deg[2]) *
      (M_PI / 180.0);
  file.prior.source = path;
  file.parent_frame = fields.parent_frame;
  file.note = fields.source;
  return file;
}

PriorFile ReadPriorFile(const std::string& path) {
  return ParsePriorFile(ReadWholeFile(path, "prior file"), path);
}

}  // namespace lkcalib
