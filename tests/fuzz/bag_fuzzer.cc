// libFuzzer target: ROS1 bags through rosbag_storage (import/ros1_bag.h), every message of
// every topic decoded as the type its connection names, and the depth and scan conversions.
#include "fuzz_common.h"
#include "fuzz_recording.h"
#include "lkcalib/import/ros1_bag.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string path = lkcalib_fuzz::WriteInput("fuzz.bag", data, size);
  return lkcalib_fuzz::ExpectParsedOrInputError(path, [&] {
    lkcalib::Ros1Bag bag(path);
    lkcalib_fuzz::DecodeEveryMessage(bag);
  });
}
