// A test fixture that runs the `lkcalib` executable in a folder of its own and captures
// its exit code, stdout and stderr (shared by the CLI tests).
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "testing/files.h"

namespace lkcalib {

struct CommandRun {
  int exit_code;
  std::string out;
  std::string err;
};

using testing::Slurp;

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = testing::FreshFolder(
        "lkcalib_cli_" +
        std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  std::string Path(const std::string& name) const { return (folder_ / name).string(); }

  CommandRun Lkcalib(const std::string& arguments) const {
    const std::string out = Path("stdout.txt"), err = Path("stderr.txt");
    const std::string command =
        std::string(LKCALIB_BINARY) + " " + arguments + " > " + out + " 2> " + err;
    const int status = std::system(command.c_str());
    return {WEXITSTATUS(status), Slurp(out), Slurp(err)};
  }

  std::filesystem::path folder_;
};

}  // namespace lkcalib
