// libFuzzer target: 2-D scans in PCD files (import/pcd_scan.h: ascii, binary and LZF
// binary_compressed) and the beam binning of the importer (import/file_import.h).
#include "fuzz_common.h"
#include "lkcalib/import/file_import.h"
#include "lkcalib/import/pcd_scan.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  return lkcalib_fuzz::ExpectParsedOrInputError("scan.pcd", [&] {
    const auto points = lkcalib::ParsePcdPoints(text, "scan.pcd");
    if (!points.empty()) lkcalib::BinScans({points}, 0.0, "scan.pcd");
  });
}
