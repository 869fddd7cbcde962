#include "lkcalib/io/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "lkcalib/common/error.h"

namespace lkcalib {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

TEST(WriteFileAtomically, ReplacesContentAndLeavesNoTemporary) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "lkcalib_atomic_test";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const std::string path = (folder / "out.yaml").string();
  WriteFileAtomically(path, "first\n");
  WriteFileAtomically(path, "second\n");
  EXPECT_EQ(Slurp(path), "second\n");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    files += entry.is_regular_file();
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(folder);
}

TEST(WriteFileAtomically, MissingFolderIsAnInputError) {
  EXPECT_THROW(WriteFileAtomically("/nonexistent/folder/out.yaml", "x"), InputError);
}

}  // namespace
}  // namespace lkcalib
