#include "lkcalib/import/import_request.h"

#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/import/file_import.h"
#include "lkcalib/import/kinect_toolbox_import.h"
#include "lkcalib/import/mcap_recording.h"
#include "lkcalib/import/ros1_bag.h"
#include "lkcalib/import/rosbag2_sqlite.h"
#include "lkcalib/io/camera_info_yaml.h"
#include "lkcalib/io/depth_unit_file.h"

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

void PrintPoses(const Dataset& dataset, const std::vector<ImportedPose>& poses, std::ostream& log) {
  // The camera is the depth stream, or the colour stream of a colour import.
  const DatasetStream* camera = dataset.Find(StreamKind::kDepth);
  if (!camera) camera = dataset.Find(StreamKind::kColor);
  const std::string kind = camera ? ToString(camera->kind) : "depth";
  int both = 0;
  for (size_t p = 0; p < poses.size(); ++p) {
    const DatasetPose& entry = dataset.poses[p];
    const bool seen = camera && entry.Has(camera->name), laser = !dataset.LaserFile(entry).empty();
    both += seen && laser;
    log << "pose " << std::setw(3) << p << "  t = " << std::fixed << std::setprecision(3)
        << std::setw(9) << poses[p].time << " s  " << kind << " " << (seen ? "yes" : "-")
        << "  laser " << (laser ? std::to_string(poses[p].scans) + " scans" : "-") << "\n";
  }
  log << "wrote " << dataset.folder << ": " << poses.size() << " poses, " << both
      << " with both devices\n";
  if (both < static_cast<int>(poses.size()))
    log << "note: extract skips the poses without both devices\n";
}

void ImportKinectToolboxFolder(const ImportRequest& request, std::ostream& log,
                               std::ostream& notes) {
  const bool others = !request.bag.empty() || !request.mcap.empty() || !request.db3.empty() ||
                      !request.tum.empty() || !request.laser_csv.empty() || !request.pcd.empty() ||
                      !request.color_images.empty();
  if (others)
    throw InputError("--kinect-toolbox: expected alone (its folder holds both cameras' frames)");
  KinectToolboxImportOptions options;
  options.folder = request.kinect_toolbox;
  options.polygons = request.roi_polygons;
  if (!request.depth_unit.empty()) {
    options.depth_unit = ReadDepthUnit(request.depth_unit);
    options.depth_unit_file = request.depth_unit;
  }
  if (!request.color_intrinsics.empty())
    options.color_intrinsics = ReadCameraInfoYaml(request.color_intrinsics).camera;
  const KinectToolboxImport result = ImportKinectToolbox(options, request.out);
  notes << result.note;
  const DatasetStream* depth = result.dataset.Find(StreamKind::kDepth);
  const DatasetStream* color = result.dataset.Find(StreamKind::kColor);
  int depth_frames = 0, color_frames = 0, rois = 0;
  for (const DatasetPose& pose : result.dataset.poses) {
    depth_frames += depth && pose.Has(depth->name);
    color_frames += color && pose.Has(color->name);
    rois += pose.roi ? 1 : 0;
  }
  log << "wrote " << request.out << ": " << result.dataset.poses.size() << " poses, "
      << depth_frames << " raw disparity frames, " << color_frames << " colour frames";
  if (color) log << " (" << color->camera.width << " x " << color->camera.height << ")";
  if (!request.roi_polygons.empty()) log << ", " << rois << " with the toolbox's polygon";
  log << "; no laser\n";
}

}  // namespace

void ImportToDataset(ImportRequest request, std::ostream& log, std::ostream& notes) {
  if (!request.kinect_toolbox.empty()) {
    ImportKinectToolboxFolder(request, log, notes);
    return;
  }
  if (!request.depth_unit.empty() || !request.roi_polygons.empty())
    throw InputError(std::string(request.depth_unit.empty() ? "--roi-polygons" : "--depth-unit") +
                     ": expected with --kinect-toolbox");
  const int recordings = !request.bag.empty() + !request.mcap.empty() + !request.db3.empty();
  const bool files = !request.tum.empty() || !request.laser_csv.empty() || !request.pcd.empty() ||
                     !request.color_images.empty();
  if (recordings + (files ? 1 : 0) != 1)
    throw InputError(
        "input: expected one of --bag, --mcap, --db3, or files (--tum or --color-images with "
        "--laser-csv or --pcd, or one of them)");
  if (!request.color_intrinsics.empty() && request.color_images.empty())
    throw InputError("--color-intrinsics: expected with --color-images");
  const std::vector<double> poses_at = ParseTimes(request.poses_at, "--poses-at", 0);
  if (recordings == 1) {
    request.stream.poses_at = poses_at;
    // Before opening: a bag's structure check reads the whole file.
    RequireEmptyOutput(request.out);
    std::unique_ptr<Recording> recording;
    if (!request.bag.empty()) {
      recording = std::make_unique<Ros1Bag>(request.bag);
    } else if (!request.mcap.empty()) {
      recording = std::make_unique<McapRecording>(request.mcap);
    } else {
      recording = std::make_unique<Rosbag2Sqlite>(request.db3);
    }
    const StreamImport result = ImportRecording(*recording, request.stream, request.out);
    notes << result.note;
    auto named = [](const std::string& topic) { return topic.empty() ? std::string("-") : topic; };
    log << "scan " << named(result.scan_topic) << ", depth " << named(result.depth_topic)
        << ", camera info " << named(result.camera_info_topic);
    if (!result.color_topic.empty())
      log << ", color " << result.color_topic << " (camera info " << result.color_info_topic << ")";
    log << "\n";
    PrintPoses(result.dataset, result.poses, log);
    return;
  }
  FileImportOptions options;
  options.tum_folder = request.tum;
  options.laser_csvs = request.laser_csv;
  options.pcd_folder = request.pcd;
  options.color_folder = request.color_images;
  if (!request.color_intrinsics.empty())
    options.color_intrinsics = ReadCameraInfoYaml(request.color_intrinsics).camera;
  else if (!request.color_images.empty())
    notes << "note: no --color-intrinsics: the colour stream has none; lkcalib "
             "camera-intrinsics finds them, or extract takes --intrinsics\n";
  options.pcd_angle_increment = request.pcd_angle_increment;
  options.split = {request.stream.pose_gap, poses_at};
  if (!request.intrinsics.empty()) {
    const std::vector<double> k = ParseTimes(request.intrinsics, "--intrinsics", 4);
    DepthIntrinsics intrinsics;
    intrinsics.fx = k[0], intrinsics.fy = k[1], intrinsics.cx = k[2], intrinsics.cy = k[3];
    if (!(k[0] > 0 && k[1] > 0)) throw InputError("--intrinsics: expected positive fx, fy");
    options.intrinsics = intrinsics;
  } else if (!request.tum.empty()) {
    notes << "note: TUM depth intrinsics: the dataset's documented ROS defaults fx = fy = "
             "525, cx = 319.5, cy = 239.5 (--intrinsics)\n";
  }
  const FileImport result = ImportFiles(options, request.out);
  PrintPoses(result.dataset, result.poses, log);
}

}  // namespace lkcalib
