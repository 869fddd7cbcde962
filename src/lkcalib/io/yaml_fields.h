// Strict field access for the YAML files of lkcalib: each getter throws InputError with
// one line "FILE: WHERE: FIELD: expected ..., got ..." (WHERE is e.g. "pose 3").
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

namespace lkcalib {

class YamlContext {
 public:
  YamlContext(std::string file, std::string where)
      : file_(std::move(file)), where_(std::move(where)) {}
  YamlContext At(const std::string& where) const { return YamlContext(file_, where); }

  [[noreturn]] void Fail(const std::string& field, const std::string& expected,
                         const YAML::Node& got) const;
  [[noreturn]] void Fail(const std::string& field, const std::string& message) const;

  // A map's key as a word; fails (naming `field`) on a key that is a list or a map.
  std::string Key(const YAML::Node& key, const std::string& field) const;
  // The child `key` of a map; fails when it is missing.
  YAML::Node Require(const YAML::Node& map, const std::string& field, const std::string& key) const;
  double FiniteDouble(const YAML::Node& node, const std::string& field) const;
  int Integer(const YAML::Node& node, const std::string& field) const;
  std::string String(const YAML::Node& node, const std::string& field) const;
  bool Bool(const YAML::Node& node, const std::string& field) const;
  // A sequence of exactly `size` finite numbers (any size when size < 0).
  std::vector<double> FiniteVector(const YAML::Node& node, const std::string& field,
                                   int size) const;

  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::string where_;
};

// Fails unless `map` is a map whose keys are all in `keys`, naming `field.key` (the
// document when `field` is empty): how the configs reject typos instead of defaulting.
void RequireKnownKeys(const YAML::Node& map, const YamlContext& context, const std::string& field,
                      const std::set<std::string>& keys);

// Loads a YAML file; a missing file or a syntax error is an InputError naming the line.
YAML::Node LoadYamlFile(const std::string& path);
YAML::Node LoadYamlString(const std::string& text, const std::string& source);
// The same, failing ("SOURCE: document: expected `what`") unless the document is a map.
YAML::Node LoadYamlMap(const std::string& text, const std::string& source, const std::string& what);

// `overlay` merged into `base` (Basalt-style overlays): maps merge key by key,
// recursively; anything else in the overlay replaces what the base had. Both unchanged.
YAML::Node MergeYaml(const YAML::Node& base, const YAML::Node& overlay);

// A YAML file that may name a `base: FILE` (relative to it) to start from: the base is
// loaded the same way (bases chain; a cycle is an error) and this file merged over it,
// without the `base` key.
YAML::Node LoadYamlWithBase(const std::string& path);

// Shortened printout of a node for error messages.
std::string Describe(const YAML::Node& node);

}  // namespace lkcalib
