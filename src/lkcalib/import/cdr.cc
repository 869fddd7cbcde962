#include "lkcalib/import/cdr.h"

#include <cstring>

#include "lkcalib/common/error.h"

namespace lkcalib {

namespace {

class CdrReader {
 public:
  CdrReader(const std::uint8_t* data, size_t size, const std::string& where)
      : data_(data), size_(size), where_(where) {
    if (size < 4) Fail("encapsulation header", "4 bytes");
    if (data[0] != 0 || data[1] > 1)
      Fail("encapsulation header", "CDR_BE (00 00) or CDR_LE (00 01)");
    little_ = data[1] == 1;
    position_ = 4;
  }

  template <typename T>
  T Read(const char* field) {
    Align(sizeof(T), field);
    Need(sizeof(T), field);
    std::uint8_t bytes[sizeof(T)];
    std::memcpy(bytes, data_ + position_, sizeof(T));
    if (!little_) {
      for (size_t k = 0; k < sizeof(T) / 2; ++k) std::swap(bytes[k], bytes[sizeof(T) - 1 - k]);
    }
    position_ += sizeof(T);
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }

  std::string String(const char* field) {
    const std::uint32_t length = Read<std::uint32_t>(field);
    Need(length, field);
    if (length == 0) return {};  // some writers omit the NUL of an empty string
    const char* begin = reinterpret_cast<const char*>(data_ + position_);
    position_ += length;
    if (begin[length - 1] != '\0') Fail(field, "a NUL-terminated string");
    return std::string(begin, length - 1);
  }

  template <typename T>
  std::vector<T> Sequence(const char* field) {
    const std::uint32_t count = Read<std::uint32_t>(field);
    if (count == 0) return {};
    Align(sizeof(T), field);
    if (count > (size_ - position_) / sizeof(T)) Fail(field, std::to_string(count) + " elements");
    std::vector<T> values(count);
    for (std::uint32_t i = 0; i < count; ++i) values[i] = Read<T>(field);
    return values;
  }

  std::vector<std::uint8_t> Bytes(const char* field) {
    const std::uint32_t count = Read<std::uint32_t>(field);
    Need(count, field);
    std::vector<std::uint8_t> values(data_ + position_, data_ + position_ + count);
    position_ += count;
    return values;
  }

  // std_msgs/Header: builtin_interfaces/Time {int32 sec, uint32 nanosec}, frame_id.
  std::string Header() {
    Read<std::int32_t>("header.stamp.sec");
    Read<std::uint32_t>("header.stamp.nanosec");
    return String("header.frame_id");
  }

 private:
  void Align(size_t alignment, const char* field) {
    const size_t offset = position_ - 4;
    const size_t padding = (alignment - offset % alignment) % alignment;
    Need(padding, field);
    position_ += padding;
  }
  void Need(size_t bytes, const char* field) {
    if (bytes > size_ - position_)
      Fail(field, std::to_string(bytes) + " more bytes at byte " + std::to_string(position_) +
                      " of " + std::to_string(size_));
  }
  [[noreturn]] void Fail(const std::string& field, const std::string& expected) const {
    throw InputError(where_ + ": CDR " + field + ": expected " + expected);
  }

  const std::uint8_t* data_;
  size_t size_;
  size_t position_ = 0;
  bool little_ = true;
  const std::string& where_;
};

}  // namespace

LaserScanMessage DecodeCdrLaserScan(const std::uint8_t* data, size_t size,
                                    const std::string& where) {
  CdrReader in(data, size, where);
  LaserScanMessage scan;
  scan.frame_id = in.Header();
  scan.angle_min = in.Read<float>("angle_min");
  scan.angle_max = in.Read<float>("angle_max");
  scan.angle_increment = in.Read<float>("angle_increment");
  scan.time_increment = in.Read<float>("time_increment");
  scan.scan_time = in.Read<float>("scan_time");
  scan.range_min = in.Read<float>("range_min");
  scan.range_max = in.Read<float>("range_max");
  scan.ranges = in.Sequence<float>("ranges");
  scan.intensities = in.Sequence<float>("intensities");
  return scan;
}

ImageMessage DecodeCdrImage(const std::uint8_t* data, size_t size, const std::string& where) {
  CdrReader in(data, size, where);
  ImageMessage image;
  image.frame_id = in.Header();
  image.height = in.Read<std::uint32_t>("height");
  image.width = in.Read<std::uint32_t>("width");
  image.encoding = in.String("encoding");
  image.is_bigendian = in.Read<std::uint8_t>("is_bigendian");
  image.step = in.Read<std::uint32_t>("step");
  image.data = in.Bytes("data");
  return image;
}

CameraInfoMessage DecodeCdrCameraInfo(const std::uint8_t* data, size_t size,
                                      const std::string& where) {
  CdrReader in(data, size, where);
  CameraInfoMessage info;
  info.frame_id = in.Header();
  info.height = in.Read<std::uint32_t>("height");
  info.width = in.Read<std::uint32_t>("width");
  info.distortion_model = in.String("distortion_model");
  info.d = in.Sequence<double>("d");
  for (double& k : info.k) k = in.Read<double>("k");
  return info;  // r, p, binning and roi follow; lkcalib does not use them
}

}  // namespace lkcalib
