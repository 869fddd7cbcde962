// Shared helpers of the simulator tests.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

#include "sim/simulator.h"

namespace lkcalib::sim {

inline std::string SourcePath(const std::string& relative) {
  return (std::filesystem::path(LKCALIB_SOURCE_DIR) / relative).string();
}

// A test's own empty folder under the temporary directory (per process: ctest runs the
// tests of one binary in parallel processes).
inline std::string FreshFolder(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                       ("lkcalib_sim_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder.string();
}

// A noise-free laser: no range noise, no dropouts, no mixed pixels.
inline void SilenceLaser(LaserConfig* laser) {
  laser->noise_sigma_near = 0.0;
  laser->noise_fraction_far = 0.0;
  laser->dropout_max = 0.0;
  laser->mixed_pixels = false;
}

}  // namespace lkcalib::sim
