#include "lkcalib/import/ros1_bag.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>

#include <algorithm>

#include "lkcalib/common/error.h"
#include "lkcalib/import/ros1_bag_check.h"

namespace lkcalib {

struct Ros1Bag::State {
  rosbag::Bag bag;
};

namespace {

class BagMessage : public RecordedMessage {
 public:
  BagMessage(const rosbag::MessageInstance& instance, std::string where)
      : instance_(instance), topic_(instance.getTopic()), where_(std::move(where)) {}
  const std::string& Topic() const override { return topic_; }
  std::int64_t TimeNs() const override {
    return static_cast<std::int64_t>(instance_.getTime().toNSec());
  }
  std::string Where() const override { return where_; }

  LaserScanMessage Scan() const override {
    const auto message = Instantiate<sensor_msgs::LaserScan>("sensor_msgs/LaserScan");
    LaserScanMessage scan;
    scan.frame_id = message->header.frame_id;
    scan.angle_min = message->angle_min;
    scan.angle_max = message->angle_max;
    scan.angle_increment = message->angle_increment;
    scan.time_increment = message->time_increment;
    scan.scan_time = message->scan_time;
    scan.range_min = message->range_min;
    scan.range_max = message->range_max;
    scan.ranges = message->ranges;
    scan.intensities = message->intensities;
    return scan;
  }
  ImageMessage Image() const override {
    const auto message = Instantiate<sensor_msgs::Image>("sensor_msgs/Image");
    ImageMessage image;
    image.frame_id = message->header.frame_id;
    image.height = message->height;
    image.width = message->width;
    image.encoding = message->encoding;
    image.is_bigendian = message->is_bigendian;
    image.step = message->step;
    image.data = message->data;
    return image;
  }
  CameraInfoMessage CameraInfo() const override {
    const auto message = Instantiate<sensor_msgs::CameraInfo>("sensor_msgs/CameraInfo");
    CameraInfoMessage info;
    info.frame_id = message->header.frame_id;
    info.height = message->height;
    info.width = message->width;
    info.distortion_model = message->distortion_model;
    info.d = message->D;
    std::copy(message->K.begin(), message->K.end(), info.k.begin());
    return info;
  }

 private:
  template <typename T>
  boost::shared_ptr<T> Instantiate(const char* type) const {
    boost::shared_ptr<T> message;
    try {
      message = instance_.instantiate<T>();
    } catch (const std::exception& error) {
      throw InputError(where_ + ": expected a " + type + " message: " + error.what());
    }
    if (!message)
      throw InputError(where_ + ": expected a " + type + " message, the bag has " +
                       instance_.getDataType() + " (md5 " + instance_.getMD5Sum() + ")");
    return message;
  }
  const rosbag::MessageInstance& instance_;
  std::string topic_;
  std::string where_;
};

}  // namespace

Ros1Bag::Ros1Bag(const std::string& path) : path_(path), state_(std::make_unique<State>()) {
  CheckRos1BagStructure(path);
  try {
    state_->bag.open(path, rosbag::bagmode::Read);
  } catch (const std::exception& error) {
    throw InputError(path + ": cannot read as a ROS1 bag: " + error.what());
  }
}

Ros1Bag::~Ros1Bag() = default;

std::vector<TopicInfo> Ros1Bag::Topics() {
  std::vector<TopicInfo> topics;
  try {
    rosbag::View view(state_->bag);
    for (const rosbag::ConnectionInfo* connection : view.getConnections()) {
      const bool seen = std::any_of(topics.begin(), topics.end(), [&](const TopicInfo& t) {
        return t.topic == connection->topic;
      });
      if (!seen) topics.push_back({connection->topic, connection->datatype});
    }
  } catch (const std::exception& error) {
    throw InputError(path_ + ": connections: " + error.what());
  }
  return topics;
}

void Ros1Bag::Visit(const std::vector<std::string>& topics,
                    const std::function<void(const RecordedMessage&)>& visit) {
  size_t ordinal = 0;
  std::string where;
  try {
    rosbag::View view(state_->bag, rosbag::TopicQuery(topics));
    for (const rosbag::MessageInstance& instance : view) {
      where = path_ + ": message " + std::to_string(ordinal++) + " (" + instance.getTopic() + ")";
      visit(BagMessage(instance, where));
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& error) {
    throw InputError((where.empty() ? path_ : where) + ": " + error.what());
  }
}

}  // namespace lkcalib
