// ROS1 bags (format 2.0; chunks plain, bz2 or lz4) through Debian's rosbag_storage
// (rosbag::Bag, rosbag::View) and sensor_msgs' generated deserialisers. Recording times
// are the bag's record times. rosbag's own exceptions (a truncated bag, an unknown
// compression, a message that does not deserialise) become InputErrors naming the file
// and the message. rosbag_storage trusts the file's lengths, so the bag's structure is
// checked first (ros1_bag_check.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "lkcalib/import/recording.h"

namespace lkcalib {

class Ros1Bag : public Recording {
 public:
  // Opens the bag; InputError when it cannot be read as a bag.
  explicit Ros1Bag(const std::string& path);
  ~Ros1Bag() override;

  const std::string& Path() const override { return path_; }
  std::vector<TopicInfo> Topics() override;
  void Visit(const std::vector<std::string>& topics,
             const std::function<void(const RecordedMessage&)>& visit) override;

 private:
  struct State;
  std::string path_;
  std::unique_ptr<State> state_;
};

}  // namespace lkcalib
