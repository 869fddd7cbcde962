// One map of a YAML config, read strictly (io/yaml_fields.h gives the one-line errors):
// every key must be known, so a typo is an error, not a default, and every value read or
// defaulted is recorded in `resolved` (the config as parsed, what a run.yaml keeps).
// A run of plain keys is read through a field table: each key declared once with the
// member it fills (hence its type), its one doc line and, for numbers, its inclusive
// range; its default is the member's value before reading.
#pragma once

#include <yaml-cpp/yaml.h>

#include <limits>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "lkcalib/io/yaml_fields.h"

namespace lkcalib {

template <typename T>
struct YamlField {
  const char* key;
  std::variant<double T::*, int T::*, bool T::*, std::string T::*> member;
  const char* doc;
  double min = -std::numeric_limits<double>::infinity();  // numbers only
  double max = std::numeric_limits<double>::infinity();
};

template <typename T>
using YamlFieldTable = std::vector<YamlField<T>>;

// The keys of `table`, and `more` (keys read by hand: sub-maps, lists).
template <typename T>
std::set<std::string> KeysOf(const YamlFieldTable<T>& table, std::set<std::string> more = {}) {
  for (const YamlField<T>& field : table) more.insert(field.key);
  return more;
}

class YamlSection {
 public:
  // `node` may be absent or null (every key takes its default); otherwise a map whose keys
  // are all in `keys`. `name` prefixes fields in errors ("laser.beams"); "" at the top.
  YamlSection(const YAML::Node& node, const YamlContext& context, std::string name,
              const std::set<std::string>& keys, const YAML::Node& resolved);

  // Reads `key` into `value` when present (the one-line error otherwise), checks a number
  // against [min, max] ("expected MIN..MAX"), and records the value in `resolved`.
  void Get(const char* key, double* value, double min = -kInfinity, double max = kInfinity) const;
  void Get(const char* key, int* value, double min = -kInfinity, double max = kInfinity) const;
  void Get(const char* key, bool* value) const;
  void Get(const char* key, std::string* value) const;

  // Every field of `table`, in its order, into `out`.
  template <typename T>
  void Read(const YamlFieldTable<T>& table, T* out) const {
    for (const YamlField<T>& field : table) {
      std::visit(
          [&](auto member) {
            using Value = std::remove_reference_t<decltype(out->*member)>;
            if constexpr (std::is_same_v<Value, double> || std::is_same_v<Value, int>) {
              Get(field.key, &(out->*member), field.min, field.max);
            } else {
              Get(field.key, &(out->*member));
            }
          },
          field.member);
    }
  }

  bool Has(const char* key) const { return present_ && node_[key].IsDefined(); }
  YAML::Node Child(const char* key) const { return Has(key) ? node_[key] : YAML::Node(); }
  std::string Field(const char* key) const { return name_.empty() ? key : name_ + "." + key; }
  const YamlContext& context() const { return context_; }

 private:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
  void CheckRange(const char* key, double value, double min, double max) const;

  YAML::Node node_;
  bool present_ = false;
  const YamlContext& context_;
  std::string name_;
  mutable YAML::Node resolved_;  // a handle: writes reach the caller's tree
};

}  // namespace lkcalib
