// libFuzzer target: the MCAP reader (import/mcap_recording.h) with CDR decoding of every
// message as the type its schema names, and the depth and scan conversions.
#include "fuzz_common.h"
#include "fuzz_recording.h"
#include "lkcalib/import/mcap_recording.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  return lkcalib_fuzz::ExpectParsedOrInputError("fuzz.mcap", [&] {
    lkcalib::McapRecording recording(std::vector<std::uint8_t>(data, data + size), "fuzz.mcap");
    lkcalib_fuzz::DecodeEveryMessage(recording);
  });
}
