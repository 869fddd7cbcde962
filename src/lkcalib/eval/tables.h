// The paper's Table 1 (mean, std, min and max of the absolute reprojection error, per
// method, in the orthogonal and beam metrics), built once and rendered for the CLI
// report (text), the experiments (csv, markdown, LaTeX) and the README comparisons.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "lkcalib/eval/summary.h"

namespace lkcalib {

// Row order of Table 1: each stat, then each metric within it.
inline constexpr const char* kTable1Stats[] = {"mean", "std", "min", "max"};
inline constexpr const char* kTable1Metrics[] = {"orthogonal", "beam"};

struct Table1Column {
  std::string method;
  SummaryStatistics orthogonal;  // of |error| over the laser points, metres
  SummaryStatistics beam;
  // Stat `stat` (index into kTable1Stats) of metric `metric` (index into kTable1Metrics).
  double Value(int stat, int metric) const;
};

// One cell of a rendered table: stat and metric indices, column index.
using Table1Cell = std::function<std::string(int stat, int metric, size_t column)>;

// Fixed-width text in centimetres, the paper's layout (`lkcalib calibrate`).
std::string FormatTable1Text(const std::vector<Table1Column>& columns);
// `| Stat | Reproj. | heading... |` with `separator` under each heading ("---:" or "---").
std::string FormatTable1Markdown(const std::vector<std::string>& headings, const Table1Cell& cell,
                                 const std::string& separator);
// A LaTeX tabular of the same rows.
std::string FormatTable1Latex(const std::vector<std::string>& headings, const Table1Cell& cell);
// `target,stat,metric,method,value_cm` rows (no header).
std::string FormatTable1Csv(const std::string& target, const std::vector<Table1Column>& columns);

}  // namespace lkcalib
