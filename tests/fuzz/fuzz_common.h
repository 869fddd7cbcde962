// Shared by the libFuzzer targets (scripts/fuzz): a parser either returns or throws an
// InputError whose message starts with the input's name (the file, then the place);
// anything else escaping (another exception type, a crash, a sanitizer report, a hang)
// is a finding.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "lkcalib/common/error.h"

namespace lkcalib_fuzz {

// A scratch folder of this process (libFuzzer runs one input at a time a process).
inline const std::string& ScratchFolder() {
  static const std::string folder = [] {
    const std::string path = "/tmp/lkcalib-fuzz-" + std::to_string(getpid());
    std::filesystem::create_directories(path);
    return path;
  }();
  return folder;
}

inline std::string WriteInput(const std::string& name, const std::uint8_t* data, size_t size) {
  const std::string path = ScratchFolder() + "/" + name;
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

template <typename Parse>
int ExpectParsedOrInputError(const std::string& source, Parse&& parse) {
  try {
    parse();
  } catch (const lkcalib::InputError& error) {
    const std::string message = error.what();
    if (message.rfind(source, 0) != 0) {
      std::fprintf(stderr, "InputError does not start with the input's name '%s': %s\n",
                   source.c_str(), message.c_str());
      std::abort();
    }
    if (message.find('\n') != std::string::npos) {
      std::fprintf(stderr, "InputError is not one line: %s\n", message.c_str());
      std::abort();
    }
  }
  return 0;
}

}  // namespace lkcalib_fuzz
