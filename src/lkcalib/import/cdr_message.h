// A recorded ROS 2 message whose bytes are CDR (cdr.h): what the MCAP and the rosbag2 sqlite3
// readers hand to the importer. The bytes are borrowed for the duration of the visit; the
// encoding the recording declares is checked before any decoding ("cdr", else an
// InputError naming the message and the recording's field that declared it).
#pragma once

#include <cstdint>
#include <string>
#include <utility>

#include "lkcalib/common/error.h"
#include "lkcalib/import/cdr.h"
#include "lkcalib/import/recording.h"

namespace lkcalib {

class CdrMessage : public RecordedMessage {
 public:
  // `encoding_field` names where the recording declares `encoding` ("channel
  // message_encoding", "topic serialization_format").
  CdrMessage(const std::string& topic, const std::string& encoding, const char* encoding_field,
             std::int64_t time, std::string where, const std::uint8_t* data, size_t size)
      : topic_(topic),
        encoding_(encoding),
        encoding_field_(encoding_field),
        time_(time),
        where_(std::move(where)),
        data_(data),
        size_(size) {}
  const std::string& Topic() const override { return topic_; }
  std::int64_t TimeNs() const override { return time_; }
  std::string Where() const override { return where_; }
  LaserScanMessage Scan() const override {
    CheckEncoding();
    return DecodeCdrLaserScan(data_, size_, where_);
  }
  ImageMessage Image() const override {
    CheckEncoding();
    return DecodeCdrImage(data_, size_, where_);
  }
  CameraInfoMessage CameraInfo() const override {
    CheckEncoding();
    return DecodeCdrCameraInfo(data_, size_, where_);
  }

 private:
  void CheckEncoding() const {
    if (encoding_ != "cdr")
      throw InputError(where_ + ": " + encoding_field_ + ": expected \"cdr\" (ROS 2), got \"" +
                       EscapeNonPrintable(encoding_) + "\"");
  }
  const std::string& topic_;
  const std::string& encoding_;
  const char* encoding_field_;
  std::int64_t time_;
  std::string where_;
  const std::uint8_t* data_;
  size_t size_;
};

}  // namespace lkcalib
