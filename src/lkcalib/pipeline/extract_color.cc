#include "lkcalib/pipeline/extract_color.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/io/camera_info_yaml.h"
#include "lkcalib/io/dataset_files.h"
#include "lkcalib/io/depth_unit_file.h"
#include "lkcalib/io/png.h"

namespace lkcalib {

PinholeCamera ColorIntrinsics(const Dataset& dataset, const ColorExtractionOptions& options) {
  const DatasetStream* stream = dataset.Find(StreamKind::kColor);
  const std::string manifest = dataset.Path("dataset.yaml");
  if (!stream) throw InputError(manifest + ": streams: expected a color stream for --camera color");
  if (options.intrinsics) {
    if (options.intrinsics->width != stream->camera.width ||
        options.intrinsics->height != stream->camera.height)
      throw InputError(manifest + ": streams." + stream->name + ": the images are " +
                       std::to_string(stream->camera.width) + "x" +
                       std::to_string(stream->camera.height) + ", the intrinsics are for " +
                       std::to_string(options.intrinsics->width) + "x" +
                       std::to_string(options.intrinsics->height));
    return *options.intrinsics;
  }
  if (!stream->intrinsics_known)
    throw InputError(manifest + ": streams." + stream->name +
                     ": no intrinsics: give --intrinsics cam.yaml (camera_info YAML), or find "
                     "them with lkcalib camera-intrinsics");
  return stream->camera;
}

ColorExtractionResult ExtractColorDataset(const Dataset& dataset, const BoardTarget& target,
                                          const ColorExtractionOptions& options) {
  ColorExtractionResult result;
  result.camera = ColorIntrinsics(dataset, options);
  const DatasetStream& color = *dataset.Find(StreamKind::kColor);
  const DatasetStream* laser = options.planes_only ? nullptr : dataset.Find(StreamKind::kLaser);
  result.correspondences.frame_plane = "camera";
  const std::vector<Eigen::Vector3d> board_points = target.Points();
  for (const DatasetPose& pose : dataset.poses) {
    ColorPoseExtraction extraction;
    extraction.id = pose.id;
    const std::string image_file = pose.File(color.name);
    const std::string laser_file = dataset.LaserFile(pose);
    if (image_file.empty() || (laser && laser_file.empty())) {
      extraction.problem = image_file.empty() ? "no colour frame" : "no laser scan";
      result.poses.push_back(std::move(extraction));
      continue;
    }
    const ColorImage image = ReadColorPng(dataset.Path(image_file));
    if (image.width != result.camera.width || image.height != result.camera.height)
      throw InputError(dataset.Path(image_file) + ": size: expected " +
                       std::to_string(result.camera.width) + "x" +
                       std::to_string(result.camera.height) + " as the camera's");
    extraction.detection = DetectBoard(image, target);
    if (!extraction.detection.found) {
      extraction.problem = "board not found: " + extraction.detection.problem;
      result.poses.push_back(std::move(extraction));
      continue;
    }
    extraction.board = EstimateBoardPose(extraction.detection, target, result.camera);
    if (!extraction.board.ok || !(extraction.board.rms_px <= options.max_rms_px)) {
      std::ostringstream why;
      why << "board pose: ";
      if (!extraction.board.ok)
        why << extraction.board.problem;
      else
        why << "reprojection rms " << std::fixed << std::setprecision(2) << extraction.board.rms_px
            << " px over " << options.max_rms_px << " px (wrong intrinsics or target file?)";
      extraction.problem = why.str();
      result.poses.push_back(std::move(extraction));
      continue;
    }
    extraction.observation.id = pose.id;
    extraction.observation.plane_in_camera = extraction.board.plane_in_camera;
    extraction.observation.plane_covariance = extraction.board.plane_covariance;
    if (!laser) {  // a capture without a laser: the board's plane alone
      extraction.ok = true;
      result.correspondences.poses.push_back(extraction.observation);
      result.poses.push_back(std::move(extraction));
      continue;
    }
    const LaserScanRecord scan = ReadLaserCsv(dataset.Path(laser_file), laser->laser);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int id : extraction.detection.ids)
      centroid += extraction.board.camera_from_board * board_points[static_cast<size_t>(id)];
    centroid /= static_cast<double>(extraction.detection.ids.size());
    const std::optional<LineFit> line =
        FitTargetLine(scan, pose.TargetBeams(options.use_ground_truth_beams), centroid,
                      options.line, &extraction.problem);
    if (!line) {
      result.poses.push_back(std::move(extraction));
      continue;
    }
    extraction.line = *line;
    extraction.observation.points_in_laser = line->points;
    extraction.ok = true;
    result.correspondences.poses.push_back(extraction.observation);
    result.poses.push_back(std::move(extraction));
  }
  return result;
}

std::string FormatColorExtractionLines(const ColorExtractionResult& result) {
  std::ostringstream out;
  for (const ColorPoseExtraction& pose : result.poses) {
    out << "pose " << std::setw(3) << pose.id << ": ";
    if (!pose.ok) {
      out << "skipped: " << pose.problem << "\n";
      continue;
    }
    out << std::fixed << std::setprecision(3) << "board " << pose.detection.ids.size()
        << " points, rms " << std::setprecision(2) << pose.board.rms_px << " px, plane d "
        << std::setprecision(3) << pose.board.plane_in_camera.distance << " m (1-sigma "
        << std::setprecision(1) << 1000 * pose.board.distance_sigma << " mm, "
        << std::setprecision(2) << pose.board.normal_sigma * 180.0 / M_PI << " deg)";
    if (pose.observation.points_in_laser.empty()) {
      out << "; no laser\n";
      continue;
    }
    out << "; laser beams " << pose.line.beams[0] << "-" << pose.line.beams[1] << ", "
        << pose.line.points.size() << " points, line rms " << std::setprecision(1)
        << 1000 * pose.line.rms << " mm\n";
  }
  return out.str();
}

BoardTarget ResolveTarget(const std::string& target_path, const std::string& dataset_folder) {
  if (!target_path.empty()) return ReadTarget(target_path);
  const std::string own = (std::filesystem::path(dataset_folder) / "target.yaml").string();
  if (std::filesystem::exists(own)) return ReadTarget(own);
  throw InputError(dataset_folder +
                   ": target: expected --target FILE (lkcalib-target/1: the board's kind, "
                   "rows, cols, square size) or a target.yaml in the dataset");
}

ColorExtractionResult ExtractColorDatasetToFile(const std::string& dataset_folder,
                                                const std::string& out,
                                                const std::string& target_path,
                                                const std::string& intrinsics_path,
                                                ColorExtractionOptions options, std::ostream& log) {
  const Dataset dataset = ReadDataset(dataset_folder);
  const BoardTarget target = ResolveTarget(target_path, dataset_folder);
  if (!CanDetect(target.kind))
    throw InputError((target_path.empty() ? dataset_folder + "/target.yaml" : target_path) +
                     ": kind: aprilgrid needs libapriltag, absent from this build");
  if (!intrinsics_path.empty()) {
    // A camera_info YAML, or the Kinect toolbox's OpenCV YAML (its colour camera rK1, rkc1).
    if (const std::optional<KinectToolboxCalibration> toolbox =
            ReadIfKinectToolboxYaml(intrinsics_path)) {
      if (!toolbox->color)
        throw InputError(intrinsics_path + ": rK1: expected the toolbox's colour camera");
      options.intrinsics = *toolbox->color;
    } else {
      options.intrinsics = ReadCameraInfoYaml(intrinsics_path).camera;
    }
  }
  std::string error;
  if (!options.line.Check(&error)) throw InputError("extraction options: " + error);
  ColorExtractionResult result = ExtractColorDataset(dataset, target, options);
  log << FormatColorExtractionLines(result);
  if (result.correspondences.poses.empty())
    throw InputError(dataset_folder + (dataset.Find(StreamKind::kLaser)
                                           ? ": poses: no pose gave both a board and a laser line"
                                           : ": poses: no pose gave a board"));
  WriteCorrespondences(out, result.correspondences);
  log << "wrote " << out << " (" << result.correspondences.poses.size() << " of "
      << result.poses.size() << " poses, planes in the colour camera's frame)\n";
  return result;
}

}  // namespace lkcalib
