// `lkcalib import`: a recording or plain files into a lkcalib-dataset/1 folder
// (src/lkcalib/import/). One source of both devices (--bag, --mcap), or files of one
// device each (--tum for depth; --laser-csv or --pcd for the laser), paired by time.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "lkcalib/cli/commands.h"
#include "lkcalib/common/error.h"
#include "lkcalib/import/file_import.h"
#include "lkcalib/import/mcap_recording.h"
#include "lkcalib/import/ros1_bag.h"
#include "lkcalib/import/stream_import.h"

namespace lkcalib {

namespace {

std::vector<double> ParseTimes(const std::string& text, const std::string& flag, size_t count) {
  std::vector<double> values;
  if (text.empty()) return values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    size_t used = 0;
    double value = NAN;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || !std::isfinite(value))
      throw InputError(flag + ": expected comma-separated numbers, got '" + text + "'");
    values.push_back(value);
  }
  if (count > 0 && values.size() != count)
    throw InputError(flag + ": expected " + std::to_string(count) + " numbers, got " +
                     std::to_string(values.size()));
  return values;
}

void PrintPoses(const Dataset& dataset, const std::vector<ImportedPose>& poses) {
  int both = 0;
  for (size_t p = 0; p < poses.size(); ++p) {
    const DatasetPose& entry = dataset.poses[p];
    both += !entry.depth.empty() && !entry.laser.empty();
    std::cout << "pose " << std::setw(3) << p << "  t = " << std::fixed << std::setprecision(3)
              << std::setw(9) << poses[p].time << " s  depth "
              << (entry.depth.empty() ? "-" : "yes") << "  laser "
              << (entry.laser.empty() ? "-" : std::to_string(poses[p].scans) + " scans") << "\n";
  }
  std::cout << "wrote " << dataset.folder << ": " << poses.size() << " poses, " << both
            << " with both devices\n";
  if (both < static_cast<int>(poses.size()))
    std::cout << "note: extract skips the poses without both devices\n";
}

}  // namespace

CommandRunner AddImportCommand(CLI::App* app) {
  struct Args {
    std::string bag, mcap, tum, pcd, out, poses_at, intrinsics;
    std::vector<std::string> laser_csv;
    StreamImportOptions stream;
    double pcd_angle_increment = 0.0;
  };
  auto args = std::make_shared<Args>();
  app->add_option("--bag", args->bag, "ROS1 bag (LaserScan, Image, CameraInfo)");
  app->add_option("--mcap", args->mcap, "ROS 2 MCAP file (CDR LaserScan, Image, CameraInfo)");
  app->add_option("--tum", args->tum, "TUM RGB-D folder (depth.txt, 16-bit PNG at 5000/m)");
  app->add_option("--laser-csv", args->laser_csv,
                  "`rostopic echo -p` LaserScan CSV files (each row a scan)");
  app->add_option("--pcd", args->pcd, "Folder of 2-D scans as PCD files (one file a scan)");
  app->add_option("--out", args->out, "Dataset folder to write (new or empty)")->required();
  app->add_option("--scan-topic", args->stream.scan_topic,
                  "LaserScan topic (default: the one LaserScan topic)");
  app->add_option("--depth-topic", args->stream.depth_topic,
                  "Depth Image topic, 16UC1 or 32FC1 (default: the one Image topic)");
  app->add_option("--camera-info-topic", args->stream.camera_info_topic,
                  "CameraInfo topic (default: the depth topic's sibling camera_info)");
  app->add_option("--pose-gap", args->stream.pose_gap,
                  "A new pose starts when depth frames are more than this apart, s")
      ->capture_default_str();
  app->add_option("--poses-at", args->poses_at,
                  "Explicit pose times T1,T2,..., s from the recording's start");
  app->add_option("--baseline", args->stream.baseline,
                  "Depth camera's stereo baseline, m (not in CameraInfo; Kinect 0.075)")
      ->capture_default_str();
  app->add_option("--intrinsics", args->intrinsics,
                  "fx,fy,cx,cy of the TUM depth camera (default TUM's 525,525,319.5,239.5)");
  app->add_option("--pcd-angle-increment", args->pcd_angle_increment,
                  "Beam spacing of the PCD scans, rad (default: from the points)");
  return [args] {
    const int recordings = !args->bag.empty() + !args->mcap.empty();
    const bool files = !args->tum.empty() || !args->laser_csv.empty() || !args->pcd.empty();
    if (recordings + (files ? 1 : 0) != 1)
      throw InputError(
          "input: expected one of --bag, --mcap, or files (--tum with --laser-csv "
          "or --pcd, or one of them)");
    const std::vector<double> poses_at = ParseTimes(args->poses_at, "--poses-at", 0);
    if (recordings == 1) {
      args->stream.poses_at = poses_at;
      // Before opening: a bag's structure check reads the whole file.
      RequireEmptyOutput(args->out);
      std::unique_ptr<Recording> recording;
      if (!args->bag.empty()) {
        recording = std::make_unique<Ros1Bag>(args->bag);
      } else {
        recording = std::make_unique<McapRecording>(args->mcap);
      }
      const StreamImport result = ImportRecording(*recording, args->stream, args->out);
      std::cout << "scan " << result.scan_topic << ", depth " << result.depth_topic
                << ", camera info " << result.camera_info_topic << "\n";
      PrintPoses(result.dataset, result.poses);
      return 0;
    }
    FileImportOptions options;
    options.tum_folder = args->tum;
    options.laser_csvs = args->laser_csv;
    options.pcd_folder = args->pcd;
    options.pcd_angle_increment = args->pcd_angle_increment;
    options.split = {args->stream.pose_gap, poses_at};
    if (!args->intrinsics.empty()) {
      const std::vector<double> k = ParseTimes(args->intrinsics, "--intrinsics", 4);
      DepthIntrinsics intrinsics;
      intrinsics.fx = k[0], intrinsics.fy = k[1], intrinsics.cx = k[2], intrinsics.cy = k[3];
      if (!(k[0] > 0 && k[1] > 0)) throw InputError("--intrinsics: expected positive fx, fy");
      options.intrinsics = intrinsics;
    } else if (!args->tum.empty()) {
      std::cerr << "note: TUM depth intrinsics: the dataset's documented ROS defaults fx = fy = "
                   "525, cx = 319.5, cy = 239.5 (--intrinsics)\n";
    }
    const FileImport result = ImportFiles(options, args->out);
    PrintPoses(result.dataset, result.poses);
    return 0;
  };
}

}  // namespace lkcalib
