// PNG files through libpng: grayscale, 8 and 16 bits a pixel, the depth images (16-bit,
// 0 = invalid), raw disparities and target masks of the dataset format; colour frames of
// any PNG colour type, read as 8-bit RGB; 8-bit RGB pictures written. 16-bit samples
// are big-endian in the file (PNG specification, section 7.2) and host order in memory.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lkcalib/sensor/color_image.h"

namespace lkcalib {

struct GrayImage {
  int width = 0, height = 0;
  int bit_depth = 0;                  // 8 or 16
  std::vector<std::uint16_t> values;  // row-major
};

// Throws InputError naming the file when it is not a readable grayscale PNG.
GrayImage ReadGrayPng(const std::string& path);
// Any PNG (grey, grey + alpha, palette, RGB, RGBA; 1 to 16 bits) as 8-bit RGB: alpha
// dropped, 16-bit samples to their high byte (as OpenCV's imread); InputError naming
// the file when it is not a PNG.
ColorImage ReadColorPng(const std::string& path);
// The bytes of a PNG of the image (bit_depth 8 keeps the low byte of each value).
std::string EncodeGrayPng(const GrayImage& image);
// The bytes of an 8-bit RGB PNG; `rgb` row-major, 3 bytes a pixel (the fusion pictures).
std::string EncodeRgbPng(int width, int height, const std::vector<std::uint8_t>& rgb);

}  // namespace lkcalib
