// libFuzzer target: the Kinect toolbox's frame files, each input through every decoder: the
// raw disparity PGM (import/kinect_toolbox_import.h), the colour JPEG through libjpeg
// (io/jpeg.h: header, then pixels) and the disparity distortion map's PFM
// (io/depth_unit_file.h, at the size its header states when small).
#include "fuzz_common.h"
#include "lkcalib/import/kinect_toolbox_import.h"
#include "lkcalib/io/depth_unit_file.h"
#include "lkcalib/io/jpeg.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  lkcalib_fuzz::ExpectParsedOrInputError("fuzz.pgm",
                                         [&] { lkcalib::DecodeKinectRawPgm(bytes, "fuzz.pgm"); });
  lkcalib_fuzz::ExpectParsedOrInputError("fuzz.jpg", [&] {
    const std::array<int, 2> wh = lkcalib::JpegSize(bytes, "fuzz.jpg");
    if (static_cast<double>(wh[0]) * wh[1] <= 4e6) lkcalib::DecodeColorJpeg(bytes, "fuzz.jpg");
  });
  lkcalib_fuzz::ExpectParsedOrInputError("fuzz.pfm",
                                         [&] { lkcalib::ParsePfm(bytes, "fuzz.pfm", 4, 3); });
  return lkcalib_fuzz::ExpectParsedOrInputError(
      "fuzz.pfm", [&] { lkcalib::ParsePfm(bytes, "fuzz.pfm", 640, 480); });
}
