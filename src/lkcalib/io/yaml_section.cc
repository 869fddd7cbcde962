#include "lkcalib/io/yaml_section.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "lkcalib/common/format.h"

namespace lkcalib {
namespace {

// A range's bound as a person wrote it (0.3, not 0.29999999999999999).
std::string Bound(double value) {
  std::ostringstream out;
  out << std::setprecision(15) << value;
  return out.str();
}

}  // namespace

YamlSection::YamlSection(const YAML::Node& node, const YamlContext& context, std::string name,
                         const std::set<std::string>& keys, const YAML::Node& resolved)
    : node_(node), context_(context), name_(std::move(name)), resolved_(resolved) {
  present_ = node_.IsDefined() && !node_.IsNull();
  if (!present_) return;
  if (!node_.IsMap()) context_.Fail(name_, "a map", node_);
  for (const auto& entry : node_) {
    const std::string key = context_.Key(entry.first, name_);
    if (!keys.count(key)) context_.Fail(Field(key.c_str()), "unknown key");
  }
}

void YamlSection::CheckRange(const char* key, double value, double min, double max) const {
  if (value >= min && value <= max) return;
  context_.Fail(Field(key),
                "expected " + Bound(min) + ".." + Bound(max) + ", got " + RoundTrip(value));
}

bool YamlSection::Present(const char* key, bool required) const {
  if (Has(key)) return true;
  if (required) context_.Fail(Field(key), std::string("missing key '") + key + "'");
  return false;
}

void YamlSection::RequireFormat(const char* expected) const {
  std::string format;
  Get("format", &format, true);
  if (format != expected) {
    context_.Fail(Field("format"),
                  std::string("expected '") + expected + "', got '" + format + "'");
  }
}

void YamlSection::Get(const char* key, double* value, double min, double max, bool required) const {
  if (Present(key, required)) {
    *value = context_.FiniteDouble(node_[key], Field(key));
    CheckRange(key, *value, min, max);
  }
  resolved_[key] = *value;
}

void YamlSection::Get(const char* key, int* value, double min, double max, bool required) const {
  if (Present(key, required)) {
    *value = context_.Integer(node_[key], Field(key));
    CheckRange(key, *value, min, max);
  }
  resolved_[key] = *value;
}

void YamlSection::Get(const char* key, std::uint64_t* value, double min, double max,
                      bool required) const {
  if (Present(key, required)) {
    const int read = context_.Integer(node_[key], Field(key));
    CheckRange(key, read, std::max(0.0, min), max);
    *value = static_cast<std::uint64_t>(read);
  }
  resolved_[key] = *value;
}

void YamlSection::Get(const char* key, std::vector<double>* values, double min, double max,
                      bool required) const {
  if (Present(key, required)) {
    *values = context_.FiniteVector(node_[key], Field(key), -1);
    if (values->empty()) context_.Fail(Field(key), "a non-empty list of numbers", node_[key]);
    for (double v : *values) {
      if (v < min || v > max) {
        context_.Fail(Field(key),
                      "values in [" + Bound(min) + ", " + Bound(max) + "], got " + RoundTrip(v));
      }
    }
  }
  resolved_[key] = *values;
}

void YamlSection::Get(const char* key, bool* value, bool required) const {
  if (Present(key, required)) *value = context_.Bool(node_[key], Field(key));
  resolved_[key] = *value;
}

void YamlSection::Get(const char* key, std::string* value, bool required) const {
  if (Present(key, required)) *value = context_.String(node_[key], Field(key));
  resolved_[key] = *value;
}

}  // namespace lkcalib
