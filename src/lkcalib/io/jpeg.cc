#include "lkcalib/io/jpeg.h"

#include <jpeglib.h>

#include <csetjmp>
#include <cstdio>

#include "lkcalib/common/error.h"
#include "lkcalib/io/read_file.h"

namespace lkcalib {
namespace {

// libjpeg reports through its error manager; ours jumps back with the message, and takes a
// warning (corrupt data that libjpeg would decode on with a grey fill) as an error too.
struct ErrorManager {
  jpeg_error_mgr base;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void OnError(j_common_ptr info) {
  auto* manager = reinterpret_cast<ErrorManager*>(info->err);
  (*info->err->format_message)(info, manager->message);
  std::longjmp(manager->jump, 1);
}

void OnMessage(j_common_ptr info, int level) {
  if (level < 0) OnError(info);  // a warning: corrupt data
}

// Decodes header only (`pixels` null) or the whole image.
std::array<int, 2> Decode(const std::string& bytes, const std::string& source, ColorImage* pixels) {
  if (bytes.size() < 3 || static_cast<unsigned char>(bytes[0]) != 0xFF ||
      static_cast<unsigned char>(bytes[1]) != 0xD8)
    throw InputError(source + ": not a JPEG file (no SOI marker FF D8)");
  jpeg_decompress_struct info;
  ErrorManager manager;
  info.err = jpeg_std_error(&manager.base);
  manager.base.error_exit = OnError;
  manager.base.emit_message = OnMessage;
  manager.message[0] = '\0';
  // Everything a longjmp may cross is trivially destructible or outside this frame.
  std::array<int, 2> size{0, 0};
  if (setjmp(manager.jump)) {
    jpeg_destroy_decompress(&info);
    throw InputError(source + ": JPEG: " + EscapeNonPrintable(manager.message));
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, reinterpret_cast<const unsigned char*>(bytes.data()),
               static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&info, TRUE);
  size = {static_cast<int>(info.image_width), static_cast<int>(info.image_height)};
  if (size[0] <= 0 || size[1] <= 0 || size[0] > 16384 || size[1] > 16384) {
    jpeg_destroy_decompress(&info);
    throw InputError(source + ": JPEG: image size " + std::to_string(size[0]) + " x " +
                     std::to_string(size[1]) + ": expected 1 to 16384 pixels a side");
  }
  if (info.jpeg_color_space == JCS_CMYK || info.jpeg_color_space == JCS_YCCK) {
    jpeg_destroy_decompress(&info);
    throw InputError(source + ": JPEG: CMYK colour: expected grey or colour (YCbCr, RGB)");
  }
  if (!pixels) {
    jpeg_destroy_decompress(&info);
    return size;
  }
  info.out_color_space = JCS_RGB;
  jpeg_start_decompress(&info);
  if (info.output_components != 3) {
    jpeg_destroy_decompress(&info);
    throw InputError(source + ": JPEG: expected 3 components after conversion to RGB");
  }
  pixels->width = size[0];
  pixels->height = size[1];
  pixels->rgb.assign(static_cast<size_t>(size[0]) * size[1] * 3, 0);
  while (info.output_scanline < info.output_height) {
    JSAMPROW row = pixels->rgb.data() + static_cast<size_t>(info.output_scanline) * size[0] * 3;
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return size;
}

}  // namespace

ColorImage DecodeColorJpeg(const std::string& bytes, const std::string& source) {
  ColorImage image;
  Decode(bytes, source, &image);
  return image;
}

std::array<int, 2> JpegSize(const std::string& bytes, const std::string& source) {
  return Decode(bytes, source, nullptr);
}

ColorImage ReadColorJpeg(const std::string& path) {
  return DecodeColorJpeg(ReadWholeFile(path, "the JPEG image"), path);
}

}  // namespace lkcalib
