// Shared by the recording fuzz targets (bag, mcap, db3): every message of every topic
// decoded as the type its recording names, and the depth and scan conversions.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "lkcalib/import/recording.h"

namespace lkcalib_fuzz {

inline void DecodeEveryMessage(lkcalib::Recording& recording) {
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
}

}  // namespace lkcalib_fuzz
