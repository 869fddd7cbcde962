// Published numbers an experiment is compared with (experiments/paper/reference.yaml,
// `lkcalib-reference/1`): the paper's Table 1 by target, stat, metric and column, and
// which of its columns each of our methods is set beside.
#pragma once

#include <map>
#include <optional>
#include <string>

namespace lkcalib {

struct PaperReference {
  std::map<std::string, std::string> columns;  // our method -> the paper's column
  // (target, stat, metric, column) -> value in cm
  std::map<std::string, double> table1;
  // The paper's value for our method, when it has one.
  std::optional<double> Table1(const std::string& target, const std::string& stat,
                               const std::string& metric, const std::string& method) const;
};

PaperReference ReadPaperReference(const std::string& path);

}  // namespace lkcalib
