// libFuzzer target: the dataset manifest reader, lkcalib-dataset/2 and /1 (io/dataset.h).
#include "fuzz_common.h"
#include "lkcalib/io/dataset.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  lkcalib_fuzz::WriteInput("dataset.yaml", data, size);
  const std::string folder = lkcalib_fuzz::ScratchFolder();
  return lkcalib_fuzz::ExpectParsedOrInputError(folder, [&] { lkcalib::ReadDataset(folder); });
}
