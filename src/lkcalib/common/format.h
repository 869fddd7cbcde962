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

}  // namespace lkcalib
