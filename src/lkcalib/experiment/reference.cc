#include "lkcalib/experiment/reference.h"

#include "lkcalib/io/yaml_fields.h"

namespace lkcalib {
namespace {

std::string Key(const std::string& target, const std::string& stat, const std::string& metric,
                const std::string& column) {
  return target + "/" + stat + "/" + metric + "/" + column;
}

}  // namespace

std::optional<double> PaperReference::Table1(const std::string& target, const std::string& stat,
                                             const std::string& metric,
                                             const std::string& method) const {
  const auto column = columns.find(method);
  if (column == columns.end()) return std::nullopt;
  const auto value = table1.find(Key(target, stat, metric, column->second));
  if (value == table1.end()) return std::nullopt;
  return value->second;
}

PaperReference ReadPaperReference(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  const YamlContext context(path, "");
  const std::string format = context.String(context.Require(root, "", "format"), "format");
  if (format != "lkcalib-reference/1")
    context.Fail("format", "expected 'lkcalib-reference/1', got '" + format + "'");
  PaperReference reference;
  const YAML::Node columns = context.Require(root, "", "columns");
  if (!columns.IsMap()) context.Fail("columns", "a map of method: paper column", columns);
  for (const auto& entry : columns) {
    const std::string method = context.Key(entry.first, "columns");
    reference.columns[method] = context.String(entry.second, "columns." + method);
  }
  const YAML::Node table = context.Require(root, "", "table1");
  const YAML::Node order = context.Require(table, "table1", "order");
  if (!order.IsSequence()) context.Fail("table1.order", "a list of the paper's columns", order);
  for (const auto& target : table) {
    const std::string name = context.Key(target.first, "table1");
    if (name == "order") continue;
    for (const auto& stat : target.second) {
      for (const auto& metric : stat.second) {
        const std::string stat_name = context.Key(stat.first, "table1." + name);
        const std::string metric_name =
            context.Key(metric.first, "table1." + name + "." + stat_name);
        const std::string field = "table1." + name + "." + stat_name + "." + metric_name;
        const std::vector<double> values =
            context.FiniteVector(metric.second, field, static_cast<int>(order.size()));
        for (size_t i = 0; i < values.size(); ++i) {
          reference
              .table1[Key(name, stat_name, metric_name, context.String(order[i], "table1.order"))] =
              values[i];
        }
      }
    }
  }
  return reference;
}

}  // namespace lkcalib
