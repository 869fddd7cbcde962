#include "lkcalib/import/ros_messages.h"

#include <cmath>
#include <cstring>

#include "lkcalib/common/error.h"

namespace lkcalib {

LaserGeometry LaserGeometryOf(const LaserScanMessage& scan, const std::string& where) {
  const bool finite = std::isfinite(scan.angle_min) && std::isfinite(scan.angle_increment) &&
                      std::isfinite(scan.range_min) && std::isfinite(scan.range_max);
  if (!finite || scan.angle_increment == 0.0F)
    throw InputError(where +
                     ": angle_min, angle_increment, range_min, range_max: expected "
                     "finite numbers and a non-zero angle_increment");
  if (!(scan.range_min >= 0.0F && scan.range_max > scan.range_min))
    throw InputError(where + ": range_min, range_max: expected 0 <= range_min < range_max, got " +
                     std::to_string(scan.range_min) + ", " + std::to_string(scan.range_max));
  if (scan.ranges.size() < 2 || scan.ranges.size() > 100000)
    throw InputError(where + ": ranges: expected 2 to 100000 beams, got " +
                     std::to_string(scan.ranges.size()));
  LaserGeometry geometry;
  geometry.angle_min = scan.angle_min;
  geometry.angle_increment = scan.angle_increment;
  geometry.beams = static_cast<int>(scan.ranges.size());
  geometry.range_min = scan.range_min;
  geometry.range_max = scan.range_max;
  return geometry;
}

LaserScanRecord ToLaserScan(const LaserScanMessage& scan, const LaserGeometry& geometry) {
  LaserScanRecord record;
  const size_t n = scan.ranges.size();
  const bool with_intensities = scan.intensities.size() == n;
  record.angles.resize(n);
  record.ranges.resize(n);
  record.intensities.resize(n);
  for (size_t i = 0; i < n; ++i) {
    record.angles[i] = geometry.angle_min + static_cast<double>(i) * geometry.angle_increment;
    const float r = scan.ranges[i];
    if (std::isfinite(r) && r >= scan.range_min && r <= scan.range_max) record.ranges[i] = r;
    if (with_intensities && std::isfinite(scan.intensities[i]))
      record.intensities[i] = scan.intensities[i];
  }
  return record;
}

DepthImage ToDepthImage(const ImageMessage& image, const std::string& where) {
  const bool is_16 = image.encoding == "16UC1" || image.encoding == "mono16";
  const bool is_32 = image.encoding == "32FC1";
  if (!is_16 && !is_32)
    throw InputError(where +
                     ": encoding: expected 16UC1 (mm) or 32FC1 (m) depth (REP-118), got \"" +
                     EscapeNonPrintable(image.encoding) + "\"");
  if (image.width == 0 || image.height == 0 || image.width > 16384 || image.height > 16384)
    throw InputError(where + ": width, height: expected 1 to 16384 pixels, got " +
                     std::to_string(image.width) + " x " + std::to_string(image.height));
  const size_t bytes = is_16 ? 2 : 4;
  const size_t row = static_cast<size_t>(image.width) * bytes;
  if (image.step < row || image.data.size() < static_cast<size_t>(image.step) * image.height)
    throw InputError(where + ": step, data: expected step >= " + std::to_string(row) +
                     " and step x height bytes, got step " + std::to_string(image.step) + " and " +
                     std::to_string(image.data.size()) + " bytes");
  DepthImage depth;
  depth.width = static_cast<int>(image.width);
  depth.height = static_cast<int>(image.height);
  depth.values.resize(static_cast<size_t>(image.width) * image.height);
  const bool swap = image.is_bigendian != 0;
  for (std::uint32_t v = 0; v < image.height; ++v) {
    const std::uint8_t* in = image.data.data() + static_cast<size_t>(v) * image.step;
    for (std::uint32_t u = 0; u < image.width; ++u) {
      std::uint8_t b[4];
      std::memcpy(b, in + u * bytes, bytes);
      if (swap) {
        for (size_t k = 0; k < bytes / 2; ++k) std::swap(b[k], b[bytes - 1 - k]);
      }
      std::uint16_t mm = 0;
      if (is_16) {
        std::memcpy(&mm, b, 2);
      } else {
        float metres = 0;
        std::memcpy(&metres, b, 4);
        if (std::isfinite(metres) && metres > 0.0F && metres * 1000.0 < 65535.5)
          mm = static_cast<std::uint16_t>(std::lround(metres * 1000.0));
      }
      depth.values[static_cast<size_t>(v) * image.width + u] = mm;
    }
  }
  return depth;
}

void RequireFocalLengths(const CameraInfoMessage& info, const std::string& where,
                         const std::string& hint) {
  const auto& k = info.k;
  for (double value : k) {
    if (!std::isfinite(value)) throw InputError(where + ": K: expected finite numbers");
  }
  if (!(k[0] > 0 && k[4] > 0))
    throw InputError(where + ": K: expected positive focal lengths K[0], K[4], got " +
                     std::to_string(k[0]) + ", " + std::to_string(k[4]) +
                     " (an uncalibrated camera publishes zeros" + hint + ")");
}

DepthIntrinsics ToDepthIntrinsics(const CameraInfoMessage& info, double baseline,
                                  const std::string& where) {
  RequireFocalLengths(info, where);
  const auto& k = info.k;
  DepthIntrinsics intrinsics;
  intrinsics.width = static_cast<int>(info.width);
  intrinsics.height = static_cast<int>(info.height);
  intrinsics.fx = k[0];
  intrinsics.fy = k[4];
  intrinsics.cx = k[2];
  intrinsics.cy = k[5];
  intrinsics.baseline = baseline;
  intrinsics.depth_scale = 0.001;
  intrinsics.raw_offset = 0.0;
  return intrinsics;
}

}  // namespace lkcalib
