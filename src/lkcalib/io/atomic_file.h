// Writes a file so that readers see either the old content or the whole new one:
// the text goes to a temporary file beside the target, which is then renamed over it.
// A failure leaves the old file untouched.
#pragma once

#include <string>

namespace lkcalib {

// Throws InputError naming the path when the folder is not writable.
void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace lkcalib
