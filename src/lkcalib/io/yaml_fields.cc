#include "lkcalib/io/yaml_fields.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/io/read_file.h"

namespace lkcalib {

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list of " + std::to_string(node.size());
  return "a map";
}

void YamlContext::Fail(const std::string& field, const std::string& expected,
                       const YAML::Node& got) const {
  Fail(field, "expected " + expected + ", got " + Describe(got));
}

void YamlContext::Fail(const std::string& field, const std::string& message) const {
  std::string line = file_ + ": ";
  if (!where_.empty()) line += where_ + ": ";
  throw InputError(line + field + ": " + message);
}

std::string YamlContext::Key(const YAML::Node& key, const std::string& field) const {
  if (!key.IsScalar()) Fail(field.empty() ? "document" : field, "keys that are words", key);
  return key.Scalar();
}

YAML::Node YamlContext::Require(const YAML::Node& map, const std::string& field,
                                const std::string& key) const {
  if (!map.IsMap()) Fail(field, "a map with key '" + key + "'", map);
  YAML::Node child = map[key];
  if (!child.IsDefined() || child.IsNull()) {
    Fail(field.empty() ? key : field + "." + key, "missing key '" + key + "'");
  }
  return child;
}

double YamlContext::FiniteDouble(const YAML::Node& node, const std::string& field) const {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) {
    Fail(field, "a number", node);
  }
  if (!std::isfinite(value)) Fail(field, "a finite number", node);
  return value;
}

int YamlContext::Integer(const YAML::Node& node, const std::string& field) const {
  long long value = 0;
  if (!node.IsScalar() || !YAML::convert<long long>::decode(node, value) ||
      value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max()) {
    Fail(field, "an integer", node);
  }
  return static_cast<int>(value);
}

std::string YamlContext::String(const YAML::Node& node, const std::string& field) const {
  if (!node.IsScalar()) Fail(field, "a string", node);
  return node.Scalar();
}

bool YamlContext::Bool(const YAML::Node& node, const std::string& field) const {
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
    Fail(field, "true or false", node);
  }
  return value;
}

std::vector<double> YamlContext::FiniteVector(const YAML::Node& node, const std::string& field,
                                              int size) const {
  const std::string expected = size < 0 ? std::string("a list of finite numbers")
                                        : "a list of " + std::to_string(size) + " finite numbers";
  if (!node.IsSequence() || (size >= 0 && static_cast<int>(node.size()) != size)) {
    Fail(field, expected, node);
  }
  std::vector<double> values;
  values.reserve(node.size());
  for (size_t i = 0; i < node.size(); ++i) {
    values.push_back(FiniteDouble(node[i], field + "[" + std::to_string(i) + "]"));
  }
  return values;
}

YAML::Node MergeYaml(const YAML::Node& base, const YAML::Node& overlay) {
  if (!overlay.IsDefined() || overlay.IsNull()) return YAML::Clone(base);
  if (!base.IsDefined() || !base.IsMap() || !overlay.IsMap()) return YAML::Clone(overlay);
  YAML::Node merged = YAML::Clone(base);
  for (const auto& entry : overlay) {
    if (!entry.first.IsScalar())
      throw InputError("overlay: expected keys that are words, got " + Describe(entry.first));
    const std::string key = entry.first.Scalar();
    merged[key] = MergeYaml(base[key], entry.second);
  }
  return merged;
}

namespace {

YAML::Node LoadWithBase(const std::string& path, std::vector<std::string>* chain) {
  for (const std::string& seen : *chain) {
    if (seen == path) throw InputError(path + ": base: the chain of bases loops back to it");
  }
  chain->push_back(path);
  YAML::Node node = LoadYamlFile(path);
  if (!node.IsMap() || !node["base"]) return node;
  const YamlContext context(path, "");
  const std::string base = context.String(node["base"], "base");
  const std::filesystem::path base_path =
      std::filesystem::path(base).is_absolute()
          ? std::filesystem::path(base)
          : (std::filesystem::path(path).parent_path() / base).lexically_normal();
  YAML::Node overlay = YAML::Clone(node);
  overlay.remove("base");
  return MergeYaml(LoadWithBase(base_path.string(), chain), overlay);
}

}  // namespace

YAML::Node LoadYamlWithBase(const std::string& path) {
  std::vector<std::string> chain;
  return LoadWithBase(path, &chain);
}

YAML::Node LoadYamlString(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    std::ostringstream message;
    message << source << ": line " << e.mark.line + 1 << ": YAML syntax error: " << e.msg;
    throw InputError(message.str());
  }
}

YAML::Node LoadYamlMap(const std::string& text, const std::string& source,
                       const std::string& what) {
  const YAML::Node root = LoadYamlString(text, source);
  if (!root.IsMap()) YamlContext(source, "").Fail("document", what, root);
  return root;
}

YAML::Node LoadYamlFile(const std::string& path) {
  return LoadYamlString(ReadWholeFile(path, "file"), path);
}

void RequireKnownKeys(const YAML::Node& map, const YamlContext& context, const std::string& field,
                      const std::set<std::string>& keys) {
  if (!map.IsMap()) context.Fail(field.empty() ? "document" : field, "a map", map);
  for (const auto& entry : map) {
    const std::string key = context.Key(entry.first, field);
    if (keys.count(key)) continue;
    std::string name = field;
    if (!name.empty()) name += ".";
    context.Fail(name + key, "unknown key");
  }
}

}  // namespace lkcalib
