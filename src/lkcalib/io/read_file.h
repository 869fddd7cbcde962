// A whole file as bytes, for the readers that parse text from memory (YAML, PCD, CSV).
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include "lkcalib/common/error.h"

namespace lkcalib {

// Throws InputError "PATH: cannot open WHAT" when the file cannot be opened.
inline std::string ReadWholeFile(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open " + what);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace lkcalib
