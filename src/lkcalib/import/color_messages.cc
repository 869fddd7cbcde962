#include "lkcalib/import/color_messages.h"

#include <cmath>

#include "lkcalib/common/error.h"

namespace lkcalib {

ColorImage ToColorImage(const ImageMessage& image, const std::string& where) {
  // Bytes a pixel, and where R, G, B are in it (grey: all three the first byte; mono16's
  // high byte is the first in big-endian data, the second in little-endian).
  size_t bytes = 0;
  int r = 0, g = 0, b = 0;
  const std::string& e = image.encoding;
  if (e == "rgb8") {
    bytes = 3, r = 0, g = 1, b = 2;
  } else if (e == "bgr8") {
    bytes = 3, r = 2, g = 1, b = 0;
  } else if (e == "rgba8") {
    bytes = 4, r = 0, g = 1, b = 2;
  } else if (e == "bgra8") {
    bytes = 4, r = 2, g = 1, b = 0;
  } else if (e == "mono8" || e == "8UC1") {
    bytes = 1, r = g = b = 0;
  } else if (e == "mono16" || e == "16UC1") {
    bytes = 2, r = g = b = image.is_bigendian ? 0 : 1;
  } else {
    throw InputError(where + ": encoding: expected rgb8, bgr8, rgba8, bgra8, mono8 or mono16 " +
                     "for a colour camera, got '" + e + "'");
  }
  const size_t row = static_cast<size_t>(image.width) * bytes;
  if (image.width == 0 || image.height == 0 || image.width > 16384 || image.height > 16384 ||
      image.step < row || image.data.size() < static_cast<size_t>(image.step) * image.height)
    throw InputError(where + ": width, height, step, data: expected 1..16384 pixels a side, " +
                     "step >= " + std::to_string(row) + " and step x height bytes, got " +
                     std::to_string(image.width) + " x " + std::to_string(image.height) +
                     ", step " + std::to_string(image.step) + ", " +
                     std::to_string(image.data.size()) + " bytes");
  ColorImage color;
  color.width = static_cast<int>(image.width);
  color.height = static_cast<int>(image.height);
  color.rgb.resize(3 * static_cast<size_t>(image.width) * image.height);
  for (std::uint32_t v = 0; v < image.height; ++v) {
    const std::uint8_t* in = image.data.data() + static_cast<size_t>(v) * image.step;
    std::uint8_t* out = color.rgb.data() + 3 * static_cast<size_t>(v) * image.width;
    for (std::uint32_t u = 0; u < image.width; ++u, in += bytes, out += 3) {
      out[0] = in[r], out[1] = in[g], out[2] = in[b];
    }
  }
  return color;
}

PinholeCamera ToPinholeCamera(const CameraInfoMessage& info, const std::string& where) {
  RequireFocalLengths(info, where, ": lkcalib camera-intrinsics");
  const auto& k = info.k;
  if (k[1] != 0.0 || k[3] != 0.0 || k[6] != 0.0 || k[7] != 0.0 || k[8] != 1.0)
    throw InputError(where + ": K: expected [fx 0 cx; 0 fy cy; 0 0 1] (no skew)");
  PinholeCamera camera;
  camera.width = static_cast<int>(info.width);
  camera.height = static_cast<int>(info.height);
  camera.fx = k[0], camera.fy = k[4], camera.cx = k[2], camera.cy = k[5];
  bool zeros = true;
  for (double d : info.d) zeros = zeros && d == 0.0;
  const std::string& model = info.distortion_model;
  if ((model.empty() || model == "plumb_bob") && info.d.size() <= 5) {
    camera.distortion = zeros ? LensDistortion::kNone : LensDistortion::kBrownConrady;
  } else if (model == "equidistant" && info.d.size() == 4) {
    camera.distortion = LensDistortion::kEquidistant;
  } else {
    throw InputError(where + ": distortion_model, D: expected plumb_bob with at most 5 " +
                     "coefficients or equidistant with 4, got '" + model + "' with " +
                     std::to_string(info.d.size()));
  }
  for (size_t i = 0; i < info.d.size(); ++i) {
    if (!std::isfinite(info.d[i])) throw InputError(where + ": D: expected finite numbers");
    camera.coefficients[i] = info.d[i];
  }
  std::string error;
  if (camera.width > 0 && !camera.Check(&error)) throw InputError(where + ": " + error);
  return camera;
}

}  // namespace lkcalib
