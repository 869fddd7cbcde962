#include "lkcalib/io/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <string>

#include "lkcalib/common/error.h"
#include "testing/files.h"

namespace lkcalib {
namespace {

using testing::Slurp;
using testing::TempFolder;

TEST(WriteFileAtomically, ReplacesContentAndLeavesNoTemporary) {
  const TempFolder folder("lkcalib_atomic");
  const std::string path = folder.Path("out.yaml");
  WriteFileAtomically(path, "first\n");
  WriteFileAtomically(path, "second\n");
  EXPECT_EQ(Slurp(path), "second\n");
  EXPECT_EQ(folder.CountFiles(), 1);
}

TEST(WriteFileAtomically, MissingFolderIsAnInputError) {
  EXPECT_THROW(WriteFileAtomically("/nonexistent/folder/out.yaml", "x"), InputError);
}

// The write fails half-way: a child process whose files may not grow past 64 KiB writes
// 1 MiB over a file. The old content must stay whole, the temporary must be gone, and the
// failure must be an InputError naming the path (exit code 0 of the child says so).
TEST(WriteFileAtomically, AWriteThatFailsHalfWayLeavesTheOldFileWhole) {
  const TempFolder folder("lkcalib_atomic");
  const std::string path = folder.Path("calibration.yaml");
  const std::string old_content = "the old calibration\n";
  WriteFileAtomically(path, old_content);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0) << std::strerror(errno);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);  // a write past the limit then fails with EFBIG
    const rlimit limit{64 * 1024, 64 * 1024};
    if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(3);
    try {
      WriteFileAtomically(path, std::string(1 << 20, 'x'));
    } catch (const InputError& error) {
      const std::string message = error.what();
      ::_exit(message.rfind(path + ": ", 0) == 0 ? 0 : 2);
    }
    ::_exit(1);  // the write claimed to succeed
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: no error, 2: the error does not name the path";
  EXPECT_EQ(Slurp(path), old_content);
  EXPECT_EQ(folder.CountFiles(), 1) << "the temporary was left behind";
}

}  // namespace
}  // namespace lkcalib
