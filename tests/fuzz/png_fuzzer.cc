// libFuzzer target: the dataset's 16-bit depth PNG reader through libpng (io/png.h).
#include "fuzz_common.h"
#include "lkcalib/io/png.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string path = lkcalib_fuzz::WriteInput("depth.png", data, size);
  return lkcalib_fuzz::ExpectParsedOrInputError(path, [&] { lkcalib::ReadGrayPng(path); });
}
