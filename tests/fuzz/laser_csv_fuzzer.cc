// libFuzzer target: the dataset's laser scan CSV (io/dataset.h ReadLaserCsv) and the
// `rostopic echo -p` LaserScan CSV of the importer (import/file_import.h).
#include "fuzz_common.h"
#include "lkcalib/import/file_import.h"
#include "lkcalib/io/dataset.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string path = lkcalib_fuzz::WriteInput("scan.csv", data, size);
  lkcalib::LaserGeometry geometry;
  geometry.beams = 8;
  lkcalib_fuzz::ExpectParsedOrInputError(path, [&] { lkcalib::ReadLaserCsv(path, geometry); });
  const std::string text(reinterpret_cast<const char*>(data), size);
  return lkcalib_fuzz::ExpectParsedOrInputError(
      "rostopic.csv", [&] { lkcalib::ParseRostopicLaserCsv(text, "rostopic.csv"); });
}
