#include "lkcalib/io/png.h"

#include <png.h>

#include <cstdio>
#include <memory>
#include <stdexcept>

#include "lkcalib/common/error.h"

namespace lkcalib {
namespace {

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};

[[noreturn]] void OnError(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}

void OnWarning(png_structp, png_const_charp) {}

void AppendBytes(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<char*>(data), length);
}

void NoFlush(png_structp) {}

}  // namespace

GrayImage ReadGrayPng(const std::string& path) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw InputError(path + ": cannot open the PNG");
  unsigned char signature[8] = {0};
  if (std::fread(signature, 1, 8, file.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    throw InputError(path + ": cannot read a PNG: no PNG signature");
  }
  std::string error;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, OnError, OnWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw std::runtime_error("libpng: out of memory");
  }
  GrayImage image;
  std::vector<png_bytep> rows;
  std::vector<unsigned char> buffer;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(path + ": cannot read a PNG: " + error);
  }
  png_init_io(png, file.get());
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info);
  const png_uint_32 height = png_get_image_height(png, info);
  const int color = png_get_color_type(png, info);
  const int depth = png_get_bit_depth(png, info);
  if (color != PNG_COLOR_TYPE_GRAY || (depth != 8 && depth != 16)) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(path +
                     ": expected a single-channel 8- or 16-bit grayscale PNG, got colour "
                     "type " +
                     std::to_string(color) + ", " + std::to_string(depth) + " bits");
  }
  if (width == 0 || height == 0 || width > 16384 || height > 16384) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(path + ": size: expected 1..16384 pixels a side");
  }
  const size_t bytes_per_pixel = depth / 8;
  buffer.resize(static_cast<size_t>(width) * height * bytes_per_pixel);
  rows.resize(height);
  for (png_uint_32 v = 0; v < height; ++v) rows[v] = buffer.data() + v * width * bytes_per_pixel;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.bit_depth = depth;
  image.values.resize(static_cast<size_t>(width) * height);
  for (size_t i = 0; i < image.values.size(); ++i) {
    image.values[i] = depth == 16
                          ? static_cast<std::uint16_t>(buffer[2 * i] << 8 | buffer[2 * i + 1])
                          : buffer[i];
  }
  return image;
}

namespace {

// The PNG of rows of `row_bytes` bytes (already in the file's sample order).
std::string EncodePng(int width, int height, int bit_depth, int color_type,
                      const std::vector<unsigned char>& buffer, size_t row_bytes) {
  std::string bytes;
  std::string error;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, OnError, OnWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("libpng: out of memory");
  }
  std::vector<png_bytep> rows(static_cast<size_t>(height));
  for (int v = 0; v < height; ++v) {
    rows[v] = const_cast<png_bytep>(buffer.data()) + static_cast<size_t>(v) * row_bytes;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("PNG encoding failed: " + error);
  }
  png_set_write_fn(png, &bytes, AppendBytes, NoFlush);
  png_set_IHDR(png, info, width, height, bit_depth, color_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 3);  // what OpenCV's imwrite used before: fast, still small
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return bytes;
}

}  // namespace

std::string EncodeGrayPng(const GrayImage& image) {
  const size_t bytes_per_pixel = image.bit_depth == 16 ? 2 : 1;
  std::vector<unsigned char> buffer(image.values.size() * bytes_per_pixel);
  for (size_t i = 0; i < image.values.size(); ++i) {
    if (bytes_per_pixel == 2) {
      buffer[2 * i] = static_cast<unsigned char>(image.values[i] >> 8);
      buffer[2 * i + 1] = static_cast<unsigned char>(image.values[i] & 0xFF);
    } else {
      buffer[i] = static_cast<unsigned char>(image.values[i] & 0xFF);
    }
  }
  return EncodePng(image.width, image.height, image.bit_depth == 16 ? 16 : 8, PNG_COLOR_TYPE_GRAY,
                   buffer, static_cast<size_t>(image.width) * bytes_per_pixel);
}

std::string EncodeRgbPng(int width, int height, const std::vector<std::uint8_t>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != 3 * static_cast<size_t>(width) * height)
    throw std::runtime_error("EncodeRgbPng: expected width x height x 3 bytes");
  return EncodePng(width, height, 8, PNG_COLOR_TYPE_RGB, rgb, 3 * static_cast<size_t>(width));
}

}  // namespace lkcalib
