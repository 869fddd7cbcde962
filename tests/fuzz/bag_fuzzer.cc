// libFuzzer target: ROS1 bags through rosbag_storage (import/ros1_bag.h), every message of
// every topic decoded as the type its connection names.
#include <map>

#include "fuzz_common.h"
#include "lkcalib/import/ros1_bag.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string path = lkcalib_fuzz::WriteInput("fuzz.bag", data, size);
  return lkcalib_fuzz::ExpectParsedOrInputError(path, [&] {
    lkcalib::Ros1Bag bag(path);
    std::vector<std::string> topics;
    std::map<std::string, std::string> type_of;
    for (const lkcalib::TopicInfo& topic : bag.Topics()) {
      topics.push_back(topic.topic);
      type_of[topic.topic] = topic.type;
    }
    bag.Visit(topics, [&](const lkcalib::RecordedMessage& message) {
      const std::string& type = type_of[message.Topic()];
      if (type == lkcalib::kLaserScanType) lkcalib::ToLaserScan(message.Scan(), {});
      if (type == lkcalib::kImageType) message.Image();
      if (type == lkcalib::kCameraInfoType) message.CameraInfo();
    });
  });
}
