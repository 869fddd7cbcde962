// libFuzzer target: the rosbag2 sqlite3 reader (import/rosbag2_sqlite.h; one .db3 in memory
// through sqlite3_deserialize) with CDR decoding of every message as the type its topic
// names, and the depth and scan conversions.
#include "fuzz_common.h"
#include "fuzz_recording.h"
#include "lkcalib/import/rosbag2_sqlite.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  return lkcalib_fuzz::ExpectParsedOrInputError("fuzz.db3", [&] {
    lkcalib::Rosbag2Sqlite recording(std::vector<std::uint8_t>(data, data + size), "fuzz.db3");
    lkcalib_fuzz::DecodeEveryMessage(recording);
  });
}
