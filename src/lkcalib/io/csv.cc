#include "lkcalib/io/csv.h"

#include <cmath>
#include <sstream>

#include "lkcalib/common/error.h"

namespace lkcalib {

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::stringstream stream(line);
  while (std::getline(stream, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

void ForEachCsvRow(
    std::istream& in,
    const std::function<void(const std::vector<std::string>& fields, int line_number)>& row) {
  std::string line;
  for (int line_number = 2; std::getline(in, line); ++line_number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    row(SplitCsvLine(line), line_number);
  }
}

std::optional<double> ParseCsvNumber(const std::string& text, const std::string& where,
                                     const std::string& name, bool empty_ok) {
  if (text.empty() && empty_ok) return std::nullopt;
  size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || !std::isfinite(value)) {
    std::string message = where;
    message.append(name)
        .append(empty_ok ? ": expected a finite number or empty, got '"
                         : ": expected a finite number, got '")
        .append(text)
        .append("'");
    throw InputError(message);
  }
  return value;
}

}  // namespace lkcalib
