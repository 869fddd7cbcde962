// libFuzzer target: CDR decoding of LaserScan, Image and CameraInfo (import/cdr.h); the
// first byte picks the message.
#include "fuzz_common.h"
#include "lkcalib/import/cdr.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  if (size == 0) return 0;
  return lkcalib_fuzz::ExpectParsedOrInputError("message", [&] {
    switch (data[0] % 3) {
      case 0:
        lkcalib::DecodeCdrLaserScan(data + 1, size - 1, "message");
        break;
      case 1:
        lkcalib::DecodeCdrImage(data + 1, size - 1, "message");
        break;
      default:
        lkcalib::DecodeCdrCameraInfo(data + 1, size - 1, "message");
    }
  });
}
