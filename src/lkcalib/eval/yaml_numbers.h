// Numbers in the flow-style YAML lists every eval writer prints: each value round-trips
// (common/format.h).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lkcalib/common/format.h"

namespace lkcalib {

// [v0, v1, ...] of an Eigen vector (or a Map of a matrix's storage).
template <typename Vector>
std::string List(const Vector& values) {
  std::string text = "[";
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(values.size()); ++i) {
    text += (i ? ", " : "") + RoundTrip(values[i]);
  }
  return text + "]";
}

inline std::string IdList(const std::vector<int>& ids) {
  std::string text = "[";
  for (size_t i = 0; i < ids.size(); ++i) text += (i ? ", " : "") + std::to_string(ids[i]);
  return text + "]";
}

}  // namespace lkcalib
