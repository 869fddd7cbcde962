// Error types shared by every stage. InputError is bad input from the user
// (a malformed file, a missing key, degenerate poses): the CLI prints its one-line
// message and exits with code 2. Anything else escaping a command is exit code 1.
#pragma once

#include <stdexcept>
#include <string>

namespace lkcalib {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace lkcalib
