// Files for tests: a test's own temporary folder, and a file's bytes.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace lkcalib::testing {

// A file's whole content, bytes as they are; "" when it cannot be read.
inline std::string Slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// `prefix` and the process id under the temporary directory, emptied first (ctest runs the
// tests of one binary in parallel processes, each needs its own folder).
inline std::filesystem::path FreshFolder(const std::string& prefix) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

// A fresh folder named after the running test, removed when the object goes.
class TempFolder {
 public:
  explicit TempFolder(const std::string& prefix = "lkcalib")
      : path_(FreshFolder(prefix + "_" +
                          ::testing::UnitTest::GetInstance()->current_test_info()->name())) {}
  ~TempFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string Path(const std::string& name) const { return (path_ / name).string(); }
  // The regular files in the folder (not below it).
  int CountFiles() const {
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(path_))
      files += entry.is_regular_file();
    return files;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace lkcalib::testing
