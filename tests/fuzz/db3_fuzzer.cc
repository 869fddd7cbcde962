// libFuzzer target: the rosbag2 sqlite3 reader (import/rosbag2_sqlite.h, one .db3 in memory through
// sqlite3_deserialize) with CDR decoding of every message as the type its schema names, and the
// depth and scan conversions.
#include <map>

#include "fuzz_common.h"
#include "lkcalib/import/rosbag2_sqlite.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  return lkcalib_fuzz::ExpectParsedOrInputError("fuzz.db3", [&] {
    lkcalib::Rosbag2Sqlite recording(std::vector<std::uint8_t>(data, data + size), "fuzz.db3");
    std::vector<std::string> topics;
    std::map<std::string, std::string> type_of;
    for (const lkcalib::TopicInfo& topic : recording.Topics()) {
      topics.push_back(topic.topic);
      type_of[topic.topic] = topic.type;
    }
    recording.Visit(topics, [&](const lkcalib::RecordedMessage& message) {
      const std::string& type = type_of[message.Topic()];
      if (type == lkcalib::kLaserScanType) {
        const lkcalib::LaserScanMessage scan = message.Scan();
        lkcalib::ToLaserScan(scan, lkcalib::LaserGeometryOf(scan, message.Where()));
      }
      if (type == lkcalib::kImageType) lkcalib::ToDepthImage(message.Image(), message.Where());
      if (type == lkcalib::kCameraInfoType)
        lkcalib::ToDepthIntrinsics(message.CameraInfo(), 0.075, message.Where());
    });
  });
}
