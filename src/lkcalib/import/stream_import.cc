#include "lkcalib/import/stream_import.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "lkcalib/common/error.h"
#include "lkcalib/import/pose_split.h"

namespace lkcalib {

std::string NormalisedType(const std::string& type) {
  const size_t slash = type.find("/msg/");
  if (slash == std::string::npos) return type;
  return type.substr(0, slash) + "/" + type.substr(slash + 5);
}

namespace {

std::string TopicList(const std::vector<TopicInfo>& topics) {
  std::string list;
  for (const TopicInfo& t : topics)
    list += (list.empty() ? "" : ", ") + t.topic + " (" + t.type + ")";
  return list.empty() ? "none" : list;
}

// The topic named `wanted` (which must have `type`), or the one topic of `type`.
std::string ChooseTopic(const Recording& recording, const std::vector<TopicInfo>& topics,
                        const std::string& wanted, const std::string& type,
                        const std::string& field, const std::string& preferred = "") {
  std::vector<std::string> of_type;
  for (const TopicInfo& t : topics) {
    if (t.type == type) of_type.push_back(t.topic);
  }
  if (!wanted.empty()) {
    for (const TopicInfo& t : topics) {
      if (t.topic != wanted) continue;
      if (t.type != type)
        throw InputError(recording.Path() + ": " + field + " " + wanted + ": expected " + type +
                         ", the recording has " + t.type);
      return wanted;
    }
    throw InputError(recording.Path() + ": " + field + " " + wanted +
                     ": no such topic; the recording has " + TopicList(topics));
  }
  if (!preferred.empty() && std::find(of_type.begin(), of_type.end(), preferred) != of_type.end())
    return preferred;
  if (of_type.size() == 1) return of_type.front();
  throw InputError(recording.Path() + ": " + field + ": expected one " + type + " topic, found " +
                   std::to_string(of_type.size()) + " (name it); the recording has " +
                   TopicList(topics));
}

size_t CountOfType(const std::vector<TopicInfo>& topics, const char* type) {
  return static_cast<size_t>(std::count_if(topics.begin(), topics.end(),
                                           [&](const TopicInfo& t) { return t.type == type; }));
}

}  // namespace

StreamImport ImportRecording(Recording& recording, const StreamImportOptions& options,
                             const std::string& out) {
  RequireEmptyOutput(out);
  const std::string& path = recording.Path();
  const std::vector<TopicInfo> topics = recording.Topics();
  if (topics.empty())
    throw InputError(path + ": no messages: the recording has no topics to import");
  if ((options.no_depth && !options.depth_topic.empty()) ||
      (options.no_laser && !options.scan_topic.empty()))
    throw InputError("--no-depth, --no-laser: not with the topic of the device left out");
  StreamImport result;
  const bool with_depth =
      !options.no_depth && (!options.depth_topic.empty() || CountOfType(topics, kImageType) > 0);
  const bool with_laser =
      !options.no_laser && (!options.scan_topic.empty() || CountOfType(topics, kLaserScanType) > 0);
  if (!with_depth && !with_laser)
    throw InputError(path + ": expected a " + kLaserScanType + " or a " + kImageType +
                     " topic to import; the recording has " + TopicList(topics));
  if (!with_depth && !options.no_depth)
    result.note = "note: no " + std::string(kImageType) + " topic: a laser-only dataset\n";
  if (!with_laser && !options.no_laser)
    result.note = "note: no " + std::string(kLaserScanType) + " topic: a depth-only dataset\n";
  if (with_laser)
    result.scan_topic =
        ChooseTopic(recording, topics, options.scan_topic, kLaserScanType, "scan topic");
  if (with_depth) {
    result.depth_topic =
        ChooseTopic(recording, topics, options.depth_topic, kImageType, "depth topic");
    const std::string parent = result.depth_topic.substr(0, result.depth_topic.rfind('/'));
    result.camera_info_topic =
        ChooseTopic(recording, topics, options.camera_info_topic, kCameraInfoType,
                    "camera info topic", parent + "/camera_info");
  }
  std::vector<std::string> wanted;
  for (const std::string* topic :
       {&result.scan_topic, &result.depth_topic, &result.camera_info_topic}) {
    if (!topic->empty()) wanted.push_back(*topic);
  }

  // Pass 1: every scan (small), the depth images' times, the first camera info.
  std::optional<CameraInfoMessage> info;
  std::string info_where;
  std::optional<LaserGeometry> geometry;
  std::vector<double> scan_times, depth_times;
  std::vector<LaserScanRecord> scans;
  recording.Visit(wanted, [&](const RecordedMessage& message) {
    const double time = static_cast<double>(message.TimeNs()) * 1e-9;
    if (message.Topic() == result.scan_topic) {
      const LaserScanMessage scan = message.Scan();
      const LaserGeometry g = LaserGeometryOf(scan, message.Where());
      if (!geometry) geometry = g;
      if (g.beams != geometry->beams || std::abs(g.angle_min - geometry->angle_min) > 1e-9 ||
          std::abs(g.angle_increment - geometry->angle_increment) > 1e-12)
        throw InputError(message.Where() +
                         ": angle_min, angle_increment, ranges: expected the "
                         "first scan's geometry (" +
                         std::to_string(geometry->beams) + " beams)");
      scans.push_back(ToLaserScan(scan, *geometry));
      scan_times.push_back(time);
    } else if (message.Topic() == result.depth_topic) {
      depth_times.push_back(time);
    } else if (!info) {
      info = message.CameraInfo();
      info_where = message.Where();
    }
  });
  if (with_depth && depth_times.empty())
    throw InputError(path + ": depth topic " + result.depth_topic + ": no message");
  if (with_laser && scans.empty())
    throw InputError(path + ": scan topic " + result.scan_topic + ": no message");
  if (with_depth && !info)
    throw InputError(path + ": camera info topic " + result.camera_info_topic + ": no message");
  const std::vector<SelectedPose> selected =
      SplitPoses(depth_times, scan_times, {}, {options.pose_gap, options.poses_at}, path);
  double start = std::numeric_limits<double>::infinity();
  if (!depth_times.empty()) start = depth_times.front();
  if (!scan_times.empty()) start = std::min(start, scan_times.front());

  // Pass 2: only the chosen depth images are decoded (in the same order as pass 1).
  std::multimap<size_t, size_t> pose_of_ordinal;
  for (size_t p = 0; p < selected.size(); ++p) {
    if (selected[p].depth) pose_of_ordinal.emplace(*selected[p].depth, p);
  }
  std::vector<ImportedPose> poses(selected.size());
  size_t ordinal = 0;
  if (with_depth) {
    recording.Visit({result.depth_topic}, [&](const RecordedMessage& message) {
      const auto range = pose_of_ordinal.equal_range(ordinal++);
      if (range.first == range.second) return;
      const DepthImage depth = ToDepthImage(message.Image(), message.Where());
      for (auto it = range.first; it != range.second; ++it) poses[it->second].depth = depth;
    });
  }

  DepthIntrinsics intrinsics;
  if (with_depth) intrinsics = ToDepthIntrinsics(*info, options.baseline, info_where);
  for (size_t p = 0; p < selected.size(); ++p) {
    ImportedPose& pose = poses[p];
    if (with_depth && !pose.depth)
      throw InputError(path + ": depth topic " + result.depth_topic + ": pose " +
                       std::to_string(p) + "'s image was not found on the second read");
    if (pose.depth) {
      if (info->width == 0 || info->height == 0) {
        intrinsics.width = pose.depth->width;
        intrinsics.height = pose.depth->height;
      }
      if (pose.depth->width != intrinsics.width || pose.depth->height != intrinsics.height)
        throw InputError(path + ": depth topic " + result.depth_topic + ": pose " +
                         std::to_string(p) + ": expected " + std::to_string(intrinsics.width) +
                         " x " + std::to_string(intrinsics.height) + " images (" + info_where +
                         "), got " + std::to_string(pose.depth->width) + " x " +
                         std::to_string(pose.depth->height));
    }
    pose.time = selected[p].time;
    for (size_t i : selected[p].scans) {
      pose.all_scans.times.push_back(scan_times[i] - start);
      pose.all_scans.scans.push_back(scans[i]);
    }
    pose.scans = static_cast<int>(pose.all_scans.scans.size());
    if (pose.scans > 0) pose.laser = MedianScan(pose.all_scans.scans);
  }

  Dataset header;
  auto named = [](const std::string& topic) { return topic.empty() ? std::string("-") : topic; };
  header.source = "imported: " + path + " (scan " + named(result.scan_topic) + ", depth " +
                  named(result.depth_topic) + ", camera info " + named(result.camera_info_topic) +
                  ")";
  if (with_depth) header.AddStream("depth", StreamKind::kDepth).depth = intrinsics;
  if (with_laser) header.AddStream("laser", StreamKind::kLaser).laser = *geometry;
  result.dataset = WriteImportedDataset(out, header, poses);
  for (ImportedPose& pose : poses) pose.depth.reset(), pose.laser.reset(), pose.all_scans = {};
  result.poses = std::move(poses);
  return result;
}

}  // namespace lkcalib
