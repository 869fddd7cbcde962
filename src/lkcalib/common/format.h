// Number formatting shared by every file writer: shortest-exact (round-trip) decimals for
// machine-read files, fixed digits for tables people read.
#pragma once

#include <iomanip>
#include <limits>
#include <sstream>
#include <string>

namespace lkcalib {

// Enough digits that reading the text back gives the same double (max_digits10).
inline std::string RoundTrip(double value) {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10) << value;
  return out.str();
}

inline std::string Fixed(double value, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

// Text for XML and HTML: & < > " as entities.
inline std::string XmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// "p = 0.0123", or "p < 1e-4" below that: a test's p-value in prose.
inline std::string PValueText(double p) {
  return p < 1e-4 ? std::string("p < 1e-4") : "p = " + Fixed(p, 4);
}

// The inside of a double-quoted YAML scalar: " and \ escaped with a backslash.
inline std::string YamlEscape(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
  return out;
}

// A CSV field: as it is, or quoted (quotes doubled) when it holds a comma, quote or newline.
inline std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// A pose's file stem in a dataset or an output folder: its id on three digits ("007").
inline std::string PoseStem(int id) {
  std::ostringstream out;
  out << std::setw(3) << std::setfill('0') << id;
  return out.str();
}

}  // namespace lkcalib
