// libFuzzer target: the depth unit's readers (io/depth_unit_file.h), each input as a file of
// either form (lkcalib-depth-unit/1, whose map is read beside it, or the Kinect toolbox's
// OpenCV YAML), then a raw frame converted through what was read and the unit written and
// read back.
#include <algorithm>

#include "fuzz_common.h"
#include "lkcalib/io/depth_unit_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string path = lkcalib_fuzz::WriteInput("unit.yaml", data, size);
  // A map named by the input is read from the scratch folder: errors name that file.
  return lkcalib_fuzz::ExpectParsedOrInputError(lkcalib_fuzz::ScratchFolder(), [&] {
    const lkcalib::DepthUnit unit = lkcalib::ReadDepthUnit(path);
    lkcalib::DepthImage raw;
    raw.width = unit.camera.width;
    raw.height = std::min(unit.camera.height, 2);
    raw.values.assign(static_cast<size_t>(raw.width) * raw.height, 0);
    for (size_t i = 0; i < raw.values.size(); ++i)
      raw.values[i] = static_cast<std::uint16_t>(i % 2048);
    lkcalib::DepthUnit without_map = unit;
    without_map.distortion.reset();
    without_map.DepthFromRaw(raw, 0.001);
    const std::string again = lkcalib_fuzz::ScratchFolder() + "/again.yaml";
    lkcalib::WriteDepthUnit(again, unit);
    lkcalib::ReadDepthUnit(again);
  });
}
