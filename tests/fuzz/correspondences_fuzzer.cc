// libFuzzer target: the lkcalib-correspondences/1 reader (io/correspondences.h).
#include "fuzz_common.h"
#include "lkcalib/io/correspondences.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  return lkcalib_fuzz::ExpectParsedOrInputError(
      "fuzz.yaml", [&] { lkcalib::ParseCorrespondences(text, "fuzz.yaml"); });
}
