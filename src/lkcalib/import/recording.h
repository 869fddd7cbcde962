// A recording of ROS messages (a ROS1 bag, a ROS2 MCAP file) as the importer sees it:
// its topics with their message types, and every message of some topics with its
// recording time and a decoder for the three messages a capture is made of. One
// interface, so that pose splitting (stream_import.h) is written once for both formats.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "lkcalib/import/ros_messages.h"

namespace lkcalib {

// ROS1 and ROS2 spell types differently; `type` is normalised to ROS1's "pkg/Name".
struct TopicInfo {
  std::string topic;
  std::string type;
};

inline constexpr char kLaserScanType[] = "sensor_msgs/LaserScan";
inline constexpr char kImageType[] = "sensor_msgs/Image";
inline constexpr char kCameraInfoType[] = "sensor_msgs/CameraInfo";

// "sensor_msgs/msg/LaserScan" (ROS2) -> "sensor_msgs/LaserScan" (ROS1 spelling).
std::string NormalisedType(const std::string& type);

class RecordedMessage {
 public:
  virtual ~RecordedMessage() = default;
  virtual const std::string& Topic() const = 0;
  // When the message was recorded, ns (ROS1: the bag's record time; MCAP: log_time).
  virtual std::int64_t TimeNs() const = 0;
  // "FILE: message N on TOPIC", for errors.
  virtual std::string Where() const = 0;
  // Decoders; each throws InputError naming Where() when the bytes are not that message.
  virtual LaserScanMessage Scan() const = 0;
  virtual ImageMessage Image() const = 0;
  virtual CameraInfoMessage CameraInfo() const = 0;
};

class Recording {
 public:
  virtual ~Recording() = default;
  virtual const std::string& Path() const = 0;
  virtual std::vector<TopicInfo> Topics() = 0;
  // Calls `visit` for every message on one of `topics`, in file order.
  virtual void Visit(const std::vector<std::string>& topics,
                     const std::function<void(const RecordedMessage&)>& visit) = 0;
};

}  // namespace lkcalib
