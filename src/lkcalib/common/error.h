// Error types shared by every stage. InputError is bad input from the user
// (a malformed file, a missing key, degenerate poses): the CLI prints its one-line
// message and exits with code 2. Anything else escaping a command is exit code 1.
// Messages name the file and the field of the input, never a command-line flag: the
// same library call serves the CLI and the experiment configs.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

namespace lkcalib {

// `text` with every byte that would not print as itself on one line escaped as \xHH:
// control characters (newlines too) and bytes that are not part of valid UTF-8. A
// binary file quoted in a message thus gives one readable line.
inline std::string EscapeNonPrintable(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  auto escape = [&out](unsigned char byte) {
    char buffer[5];
    std::snprintf(buffer, sizeof(buffer), "\\x%02X", byte);
    out += buffer;
  };
  const size_t n = text.size();
  for (size_t i = 0; i < n;) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte >= 0x20 && byte < 0x7F) {
      out += text[i++];
      continue;
    }
    // A well-formed UTF-8 sequence of 2-4 bytes (no overlongs, no surrogates) stays.
    int length = 0;
    if (byte >= 0xC2 && byte <= 0xDF) length = 2;
    if (byte >= 0xE0 && byte <= 0xEF) length = 3;
    if (byte >= 0xF0 && byte <= 0xF4) length = 4;
    bool valid = length > 0 && i + length <= n;
    for (int k = 1; valid && k < length; ++k) {
      valid = (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
    }
    if (valid && length >= 3) {
      const auto second = static_cast<unsigned char>(text[i + 1]);
      if (byte == 0xE0 && second < 0xA0) valid = false;  // overlong
      if (byte == 0xED && second > 0x9F) valid = false;  // surrogate
      if (byte == 0xF0 && second < 0x90) valid = false;  // overlong
      if (byte == 0xF4 && second > 0x8F) valid = false;  // beyond U+10FFFF
    }
    if (valid) {
      out.append(text, i, length);
      i += length;
    } else {
      escape(byte);
      ++i;
    }
  }
  return out;
}

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message)
      : std::runtime_error(EscapeNonPrintable(message)) {}
};

}  // namespace lkcalib
