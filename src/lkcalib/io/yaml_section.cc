#include "lkcalib/io/yaml_section.h"

#include "lkcalib/common/format.h"

namespace lkcalib {

YamlSection::YamlSection(const YAML::Node& node, const YamlContext& context, std::string name,
                         const std::set<std::string>& keys, const YAML::Node& resolved)
    : node_(node), context_(context), name_(std::move(name)), resolved_(resolved) {
  present_ = node_.IsDefined() && !node_.IsNull();
  if (!present_) return;
  if (!node_.IsMap()) context_.Fail(name_, "a map", node_);
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (!keys.count(key)) context_.Fail(Field(key.c_str()), "unknown key");
  }
}

void YamlSection::CheckRange(const char* key, double value, double min, double max) const {
  if (value >= min && value <= max) return;
  context_.Fail(Field(key), "expected " + RoundTrip(min) + ".." + RoundTrip(max));
}

void YamlSection::Get(const char* key, double* value, double min, double max) const {
  if (Has(key)) {
    *value = context_.FiniteDouble(node_[key], Field(key));
    CheckRange(key, *value, min, max);
  }
  resolved_[key] = *value;
}

void YamlSection::Get(const char* key, int* value, double min, double max) const {
  if (Has(key)) {
    *value = context_.Integer(node_[key], Field(key));
    CheckRange(key, *value, min, max);
  }
  resolved_[key] = *value;
}

void YamlSection::Get(const char* key, bool* value) const {
  if (Has(key)) *value = context_.Bool(node_[key], Field(key));
  resolved_[key] = *value;
}

void YamlSection::Get(const char* key, std::string* value) const {
  if (Has(key)) *value = context_.String(node_[key], Field(key));
  resolved_[key] = *value;
}

}  // namespace lkcalib
