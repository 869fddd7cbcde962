// One map of a YAML config, read strictly (io/yaml_fields.h gives the one-line errors):
// every key must be known, so a typo is an error, not a default, and every value read or
// defaulted is recorded in `resolved` (the config as parsed, what a run.yaml keeps).
// A run of plain keys is read through a field table: each key declared once with the
// member it fills (hence its type: a number, a flag, a word, a list of numbers), its one
// doc line, for numbers (and each number of a list) its inclusive range, and whether it
// is required; an optional key's default is the member's value before reading.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "lkcalib/io/yaml_fields.h"

namespace lkcalib {

// YamlField::required: a missing key is an error ("missing key 'seed'"), not a default.
inline constexpr bool kRequired = true;

template <typename T>
struct YamlField {
  const char* key;
  std::variant<double T::*, int T::*, std::uint64_t T::*, bool T::*, std::string T::*,
               std::vector<double> T::*>
      member;
  const char* doc;
  double min = -std::numeric_limits<double>::infinity();  // numbers, and a list's values
  double max = std::numeric_limits<double>::infinity();
  bool required = false;  // kRequired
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
  // against [min, max] ("expected MIN..MAX"), and records the value in `resolved`. A
  // required key must be present; an optional one keeps `value` when absent. A list is
  // non-empty, every value finite and within [min, max].
  void Get(const char* key, double* value, double min = -kInfinity, double max = kInfinity,
           bool required = false) const;
  void Get(const char* key, int* value, double min = -kInfinity, double max = kInfinity,
           bool required = false) const;
  void Get(const char* key, std::uint64_t* value, double min, double max,
           bool required = false) const;
  void Get(const char* key, std::vector<double>* values, double min, double max,
           bool required = false) const;
  void Get(const char* key, bool* value, bool required = false) const;
  void Get(const char* key, std::string* value, bool required = false) const;

  // The required `format` key, which must be `expected` ("expected 'X', got 'Y'").
  void RequireFormat(const char* expected) const;

  // Every field of `table`, in its order, into `out`.
  template <typename T>
  void Read(const YamlFieldTable<T>& table, T* out) const {
    for (const YamlField<T>& field : table) {
      std::visit(
          [&](auto member) {
            using Value = std::remove_reference_t<decltype(out->*member)>;
            if constexpr (std::is_same_v<Value, bool> || std::is_same_v<Value, std::string>) {
              Get(field.key, &(out->*member), field.required);
            } else {
              Get(field.key, &(out->*member), field.min, field.max, field.required);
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
  // False when `key` is absent; fails when it is absent and required.
  bool Present(const char* key, bool required) const;

  YAML::Node node_;
  bool present_ = false;
  const YamlContext& context_;
  std::string name_;
  mutable YAML::Node resolved_;  // a handle: writes reach the caller's tree
};

}  // namespace lkcalib
