#include "lkcalib/eval/tables.h"

#include <iomanip>
#include <sstream>

#include "lkcalib/common/format.h"

namespace lkcalib {

double Table1Column::Value(int stat, int metric) const {
  const SummaryStatistics& s = metric == 0 ? orthogonal : beam;
  const double values[] = {s.mean, s.std_dev, s.min, s.max};
  return values[stat];
}

std::string FormatTable1Text(const std::vector<Table1Column>& columns) {
  static const char* const kStatNames[] = {"Mean", "Std", "Min", "Max"};
  static const char* const kMetricNames[] = {"Orthog.", "Beam"};
  std::ostringstream out;
  out << std::left << std::setw(6) << "Stat" << std::setw(9) << "Reproj.";
  for (const Table1Column& column : columns) out << std::right << std::setw(10) << column.method;
  out << "\n";
  for (int stat = 0; stat < 4; ++stat) {
    for (int metric = 0; metric < 2; ++metric) {
      out << std::left << std::setw(6) << (metric == 0 ? kStatNames[stat] : "") << std::setw(9)
          << kMetricNames[metric];
      for (const Table1Column& column : columns) {
        out << std::right << std::setw(10) << std::fixed << std::setprecision(2)
            << 100.0 * column.Value(stat, metric);
      }
      out << "\n";
    }
  }
  return out.str();
}

std::string FormatTable1Markdown(const std::vector<std::string>& headings, const Table1Cell& cell,
                                 const std::string& separator) {
  std::string out = "| Stat | Reproj. |";
  for (const std::string& heading : headings) out += " " + heading + " |";
  out += "\n|---|---|";
  for (size_t i = 0; i < headings.size(); ++i) out += separator + "|";
  out += "\n";
  for (int stat = 0; stat < 4; ++stat) {
    for (int metric = 0; metric < 2; ++metric) {
      out += std::string("| ") + (metric == 0 ? kTable1Stats[stat] : "") + " | " +
             kTable1Metrics[metric] + " |";
      for (size_t c = 0; c < headings.size(); ++c) out += " " + cell(stat, metric, c) + " |";
      out += "\n";
    }
  }
  return out;
}

std::string FormatTable1Latex(const std::vector<std::string>& headings, const Table1Cell& cell) {
  std::string out =
      "\\begin{tabular}{ll" + std::string(headings.size(), 'r') + "}\n\\hline\nStat & Reproj.";
  for (const std::string& heading : headings) out += " & " + heading;
  out += " \\\\\n\\hline\n";
  for (int stat = 0; stat < 4; ++stat) {
    for (int metric = 0; metric < 2; ++metric) {
      out += std::string(metric == 0 ? kTable1Stats[stat] : "") + " & " + kTable1Metrics[metric];
      for (size_t c = 0; c < headings.size(); ++c) out += " & " + cell(stat, metric, c);
      out += " \\\\\n";
    }
  }
  return out + "\\hline\n\\end{tabular}\n";
}

std::string FormatTable1Csv(const std::string& target, const std::vector<Table1Column>& columns) {
  std::string out;
  for (int stat = 0; stat < 4; ++stat) {
    for (int metric = 0; metric < 2; ++metric) {
      for (const Table1Column& column : columns) {
        out += target + "," + kTable1Stats[stat] + "," + kTable1Metrics[metric] + "," +
               column.method + "," + Fixed(100 * column.Value(stat, metric), 4) + "\n";
      }
    }
  }
  return out;
}

}  // namespace lkcalib
