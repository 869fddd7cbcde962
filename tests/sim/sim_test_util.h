// Shared helpers of the simulator tests.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

#include "sim/simulator.h"
#include "testing/files.h"

namespace lkcalib::sim {

inline std::string SourcePath(const std::string& relative) {
  return (std::filesystem::path(LKCALIB_SOURCE_DIR) / relative).string();
}

// A test's own empty folder under the temporary directory (per process: ctest runs the
// tests of one binary in parallel processes).
inline std::string FreshFolder(const std::string& name) {
  return testing::FreshFolder("lkcalib_sim_" + name).string();
}

// A noise-free laser: no range noise, no dropouts, no mixed pixels.
inline void SilenceLaser(LaserConfig* laser) {
  laser->noise_sigma_near = 0.0;
  laser->noise_fraction_far = 0.0;
  laser->dropout_max = 0.0;
  laser->mixed_pixels = false;
}

}  // namespace lkcalib::sim
