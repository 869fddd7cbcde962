// libFuzzer target: the lkcalib-calibration/1 reader (io/calibration.h), and the export of
// every method it accepts (io/calibration_export.h).
#include "fuzz_common.h"
#include "lkcalib/io/calibration.h"
#include "lkcalib/io/calibration_export.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  return lkcalib_fuzz::ExpectParsedOrInputError("fuzz.yaml", [&] {
    const lkcalib::CalibrationFile file = lkcalib::ParseCalibration(text, "fuzz.yaml");
    for (const lkcalib::CalibratedMethod& method : file.methods) {
      lkcalib::ExportOptions options;
      options.format = lkcalib::ExportFormat::kYaml;
      lkcalib::FormatExport(method.depth_from_laser, method.covariance, options, method.name,
                            "fuzz.yaml");
    }
  });
}
