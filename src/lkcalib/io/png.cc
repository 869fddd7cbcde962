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

namespace {

// The rows of a PNG as `transform` asks libpng to deliver them: `transform` sees the
// header (width, height, colour type, bit depth), sets libpng's transformations and
// returns the bytes a delivered pixel has, or throws (through the caller) by returning 0
// with `refusal` set. The size is checked here. The caller converts the rows.
struct DecodedPng {
  png_uint_32 width = 0, height = 0;
  int color = 0, depth = 0;
  size_t bytes_per_pixel = 0;
  std::vector<unsigned char> buffer;  // height rows of width * bytes_per_pixel
};

template <typename Transform>
DecodedPng DecodePng(const std::string& path, Transform&& transform) {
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
  DecodedPng decoded;
  std::vector<png_bytep> rows;
  std::string refusal;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(path + ": cannot read a PNG: " + error);
  }
  png_init_io(png, file.get());
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  decoded.width = png_get_image_width(png, info);
  decoded.height = png_get_image_height(png, info);
  decoded.color = png_get_color_type(png, info);
  decoded.depth = png_get_bit_depth(png, info);
  decoded.bytes_per_pixel = transform(png, info, decoded, &refusal);
  if (decoded.bytes_per_pixel == 0) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(path + ": " + refusal);
  }
  if (decoded.width == 0 || decoded.height == 0 || decoded.width > 16384 ||
      decoded.height > 16384) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(path + ": size: expected 1..16384 pixels a side");
  }
  png_read_update_info(png, info);
  const size_t row_bytes = static_cast<size_t>(decoded.width) * decoded.bytes_per_pixel;
  if (png_get_rowbytes(png, info) != row_bytes) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(path + ": cannot read a PNG: unexpected row size");
  }
  decoded.buffer.resize(row_bytes * decoded.height);
  rows.resize(decoded.height);
  for (png_uint_32 v = 0; v < decoded.height; ++v) rows[v] = decoded.buffer.data() + v * row_bytes;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return decoded;
}

}  // namespace

GrayImage ReadGrayPng(const std::string& path) {
  const DecodedPng decoded =
      DecodePng(path, [](png_structp, png_infop, const DecodedPng& header, std::string* refusal) {
        if (header.color != PNG_COLOR_TYPE_GRAY || (header.depth != 8 && header.depth != 16)) {
          *refusal = "expected a single-channel 8- or 16-bit grayscale PNG, got colour type " +
                     std::to_string(header.color) + ", " + std::to_string(header.depth) + " bits";
          return size_t{0};
        }
        return static_cast<size_t>(header.depth / 8);
      });
  GrayImage image;
  image.width = static_cast<int>(decoded.width);
  image.height = static_cast<int>(decoded.height);
  image.bit_depth = decoded.depth;
  image.values.resize(static_cast<size_t>(decoded.width) * decoded.height);
  const std::vector<unsigned char>& buffer = decoded.buffer;
  for (size_t i = 0; i < image.values.size(); ++i) {
    image.values[i] = decoded.depth == 16
                          ? static_cast<std::uint16_t>(buffer[2 * i] << 8 | buffer[2 * i + 1])
                          : buffer[i];
  }
  return image;
}

ColorImage ReadColorPng(const std::string& path) {
  const DecodedPng decoded =
      DecodePng(path, [](png_structp png, png_infop info, const DecodedPng& header, std::string*) {
        // Every PNG colour type and depth (PNG specification, 11.2.2) to 8-bit RGB: the
        // palette and transparency expanded, grey copied to the three channels, alpha
        // dropped (no compositing), 16-bit samples cut to their high byte.
        if (header.color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
        if (header.color == PNG_COLOR_TYPE_GRAY && header.depth < 8)
          png_set_expand_gray_1_2_4_to_8(png);
        if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
        if (header.depth == 16) png_set_strip_16(png);  // the high byte, as OpenCV reads it
        if (header.color == PNG_COLOR_TYPE_GRAY || header.color == PNG_COLOR_TYPE_GRAY_ALPHA)
          png_set_gray_to_rgb(png);
        png_set_strip_alpha(png);
        return size_t{3};
      });
  ColorImage image;
  image.width = static_cast<int>(decoded.width);
  image.height = static_cast<int>(decoded.height);
  image.rgb = decoded.buffer;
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
