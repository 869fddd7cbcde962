// A decoded colour frame: 8-bit RGB, row-major, 3 bytes a pixel, whatever the file held
// (grey, palette, alpha and 16-bit samples are converted on reading, io/png.h).
#pragma once

#include <cstdint>
#include <vector>

namespace lkcalib {

struct ColorImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;

  // ITU-R BT.601 luma (0.299 R + 0.587 G + 0.114 B, 14-bit fixed point, rounded), for
  // detectors that work on grey images: OpenCV's COLOR_RGB2GRAY within 1 (its rounding).
  std::vector<std::uint8_t> Grey() const {
    std::vector<std::uint8_t> grey(rgb.size() / 3);
    for (size_t i = 0; i < grey.size(); ++i) {
      const int y = 4899 * rgb[3 * i] + 9617 * rgb[3 * i + 1] + 1868 * rgb[3 * i + 2];
      grey[i] = static_cast<std::uint8_t>((y + 8192) >> 14);
    }
    return grey;
  }
};

}  // namespace lkcalib
