#include "lkcalib/import/stream_import.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "lkcalib/common/error.h"
#include "lkcalib/import/color_messages.h"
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

// The topic named `wanted` (which must have `type`), or the one topic of `type` other than
// `taken`.
std::string ChooseTopic(const Recording& recording, const std::vector<TopicInfo>& topics,
                        const std::string& wanted, const std::string& type,
                        const std::string& field, const std::string& preferred = "",
                        const std::string& taken = "") {
  std::vector<std::string> of_type;
  for (const TopicInfo& t : topics) {
    if (t.type == type && t.topic != taken) of_type.push_back(t.topic);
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

size_t CountOfType(const std::vector<TopicInfo>& topics, const char* type,
                   const std::string& taken = "") {
  return static_cast<size_t>(std::count_if(topics.begin(), topics.end(), [&](const TopicInfo& t) {
    return t.type == type && t.topic != taken;
  }));
}

// Per pose, the index of the colour frame nearest its depth frame within `tolerance`.
std::vector<std::optional<size_t>> NearestFrames(const std::vector<SelectedPose>& poses,
                                                 const std::vector<double>& depth_times,
                                                 const std::vector<double>& color_times,
                                                 double tolerance) {
  std::vector<std::optional<size_t>> nearest(poses.size());
  for (size_t p = 0; p < poses.size(); ++p) {
    if (!poses[p].depth) continue;
    const double t = depth_times[*poses[p].depth];
    for (size_t i = 0; i < color_times.size(); ++i) {
      if (std::abs(color_times[i] - t) <= tolerance &&
          (!nearest[p] || std::abs(color_times[i] - t) < std::abs(color_times[*nearest[p]] - t)))
        nearest[p] = i;
    }
  }
  return nearest;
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
  const bool with_color = !options.color_topic.empty();
  if (with_color) {
    result.color_topic =
        ChooseTopic(recording, topics, options.color_topic, kImageType, "color topic");
    const std::string parent = result.color_topic.substr(0, result.color_topic.rfind('/'));
    result.color_info_topic =
        ChooseTopic(recording, topics, options.color_info_topic, kCameraInfoType,
                    "color camera info topic", parent + "/camera_info");
  }
  const bool with_depth =
      !options.no_depth &&
      (!options.depth_topic.empty() || CountOfType(topics, kImageType, result.color_topic) > 0);
  const bool with_laser =
      !options.no_laser && (!options.scan_topic.empty() || CountOfType(topics, kLaserScanType) > 0);
  if (!with_depth && !with_laser)
    throw InputError(path + ": expected a " + kLaserScanType + " or a " + kImageType +
                     " topic to import; the recording has " + TopicList(topics));
  if (!with_depth && !options.no_depth)
    result.note = "note: no " + std::string(kImageType) + " topic: a laser-only dataset\n";
  if (!with_depth && !options.no_depth && with_color)
    result.note =
        "note: no depth " + std::string(kImageType) + " topic: a colour and laser dataset\n";
  if (!with_laser && !options.no_laser)
    result.note = "note: no " + std::string(kLaserScanType) + " topic: a depth-only dataset\n";
  if (with_laser)
    result.scan_topic =
        ChooseTopic(recording, topics, options.scan_topic, kLaserScanType, "scan topic");
  if (with_depth) {
    result.depth_topic = ChooseTopic(recording, topics, options.depth_topic, kImageType,
                                     "depth topic", "", result.color_topic);
    const std::string parent = result.depth_topic.substr(0, result.depth_topic.rfind('/'));
    result.camera_info_topic =
        ChooseTopic(recording, topics, options.camera_info_topic, kCameraInfoType,
                    "camera info topic", parent + "/camera_info", result.color_info_topic);
  }
  if (with_color && (result.color_topic == result.depth_topic ||
                     result.color_info_topic == result.camera_info_topic))
    throw InputError("--color-topic: expected topics other than the depth camera's");
  std::vector<std::string> wanted;
  for (const std::string* topic :
       {&result.scan_topic, &result.depth_topic, &result.camera_info_topic, &result.color_topic,
        &result.color_info_topic}) {
    if (!topic->empty()) wanted.push_back(*topic);
  }

  // Pass 1: every scan (small), the depth images' times, the first camera info.
  std::optional<CameraInfoMessage> info, color_info;
  std::string info_where, color_info_where;
  std::vector<double> color_times;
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
    } else if (message.Topic() == result.color_topic) {
      color_times.push_back(time);
    } else if (message.Topic() == result.color_info_topic) {
      if (!color_info) color_info = message.CameraInfo(), color_info_where = message.Where();
    } else if (!info) {
      info = message.CameraInfo();
      info_where = message.Where();
    }
  });
  if (with_color && color_times.empty())
    throw InputError(path + ": color topic " + result.color_topic + ": no message");
  if (with_color && !color_info)
    throw InputError(path + ": color camera info topic " + result.color_info_topic +
                     ": no message");
  if (with_depth && depth_times.empty())
    throw InputError(path + ": depth topic " + result.depth_topic + ": no message");
  if (with_laser && scans.empty())
    throw InputError(path + ": scan topic " + result.scan_topic + ": no message");
  if (with_depth && !info)
    throw InputError(path + ": camera info topic " + result.camera_info_topic + ": no message");
  // Without depth, the colour frames set the poses.
  const std::vector<double>& frame_times = with_depth ? depth_times : color_times;
  const std::vector<SelectedPose> selected =
      SplitPoses(frame_times, scan_times, {}, {options.pose_gap, options.poses_at}, path);
  std::vector<std::optional<size_t>> color_of_pose(selected.size());
  if (with_color && with_depth) {
    color_of_pose = NearestFrames(selected, depth_times, color_times, options.pose_gap / 2);
  } else if (with_color) {
    for (size_t p = 0; p < selected.size(); ++p) color_of_pose[p] = selected[p].depth;
  }
  double start = std::numeric_limits<double>::infinity();
  if (!frame_times.empty()) start = frame_times.front();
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

  if (with_color) {
    std::multimap<size_t, size_t> pose_of_frame;
    for (size_t p = 0; p < selected.size(); ++p) {
      if (color_of_pose[p]) pose_of_frame.emplace(*color_of_pose[p], p);
    }
    size_t frame = 0;
    recording.Visit({result.color_topic}, [&](const RecordedMessage& message) {
      const auto range = pose_of_frame.equal_range(frame++);
      if (range.first == range.second) return;
      const ColorImage color = ToColorImage(message.Image(), message.Where());
      for (auto it = range.first; it != range.second; ++it) poses[it->second].color = color;
    });
  }
  PinholeCamera color_camera;
  if (with_color) {
    color_camera = ToPinholeCamera(*color_info, color_info_where);
    for (const ImportedPose& pose : poses) {
      if (!pose.color) continue;
      if (color_camera.width == 0) color_camera.width = pose.color->width;
      if (color_camera.height == 0) color_camera.height = pose.color->height;
      if (pose.color->width != color_camera.width || pose.color->height != color_camera.height)
        throw InputError(path + ": color topic " + result.color_topic + ": expected " +
                         std::to_string(color_camera.width) + " x " +
                         std::to_string(color_camera.height) + " images (" + color_info_where +
                         "), got " + std::to_string(pose.color->width) + " x " +
                         std::to_string(pose.color->height));
    }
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
                  (with_color ? ", color " + result.color_topic : std::string()) + ")";
  if (with_depth) header.AddStream("depth", StreamKind::kDepth).depth = intrinsics;
  if (with_color) header.AddStream("color", StreamKind::kColor).camera = color_camera;
  if (with_laser) header.AddStream("laser", StreamKind::kLaser).laser = *geometry;
  result.dataset = WriteImportedDataset(out, header, poses);
  for (ImportedPose& pose : poses)
    pose.depth.reset(), pose.color.reset(), pose.laser.reset(), pose.all_scans = {};
  result.poses = std::move(poses);
  return result;
}

}  // namespace lkcalib
