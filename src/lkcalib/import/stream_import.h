// A recording (ROS1 bag, ROS2 MCAP or sqlite3 bag) into a dataset: the laser, depth and
// camera-info topics chosen by name or by type (and a colour camera's, by name), the stream split
// into static poses, and per pose the first depth image and the per-beam median of the laser scans
// within it, with every one of those scans kept beside it (the laser stream's raw file). A
// recording of one device gives a dataset of that device: poses then split on its own gaps.
//
// Times are recording times (ROS1 bag record time, MCAP log_time); poses are split as
// pose_split.h says.
#pragma once

#include <string>
#include <vector>

#include "lkcalib/import/imported_dataset.h"
#include "lkcalib/import/recording.h"
#include "lkcalib/io/dataset.h"

namespace lkcalib {

struct StreamImportOptions {
  // Empty: the one topic of the type (sensor_msgs/LaserScan, sensor_msgs/Image); the
  // camera info defaults to the depth topic's sibling `camera_info`, or the one topic.
  std::string scan_topic, depth_topic, camera_info_topic;
  // A colour camera: only when named (a capture often has an rgb Image topic beside the
  // depth one); its camera info defaults to the topic's sibling `camera_info`. Each pose
  // takes the colour frame nearest its depth frame (within pose_gap / 2), or, without
  // depth, the poses split on the colour frames.
  std::string color_topic, color_info_topic;
  double pose_gap = 1.0;         // s
  std::vector<double> poses_at;  // s from the start; empty: split on gaps
  // CameraInfo has no stereo baseline; the Kinect's (used only by rt-depth's prior).
  double baseline = 0.075;
  // One device only: leave the depth (or the laser) out even when the recording has it.
  // Without these, a recording with no Image (no LaserScan) topic is imported laser-only
  // (depth-only) and says so.
  bool no_depth = false, no_laser = false;
};

struct StreamImport {
  Dataset dataset;                  // as written (folder = out)
  std::vector<ImportedPose> poses;  // times and scan counts, for the summary (no pixels)
  std::string scan_topic, depth_topic, camera_info_topic;  // "" for a device left out
  std::string color_topic, color_info_topic;
  std::string note;  // why a device was left out, when it was not asked for
};

StreamImport ImportRecording(Recording& recording, const StreamImportOptions& options,
                             const std::string& out);

}  // namespace lkcalib
