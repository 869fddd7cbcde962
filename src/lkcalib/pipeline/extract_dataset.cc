#include "lkcalib/pipeline/extract_dataset.h"

#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/common/format.h"
#include "lkcalib/io/calibration.h"
#include "lkcalib/io/pose_depth.h"

namespace lkcalib {

namespace {

DepthImage DepthFrame(const Dataset& dataset, const DatasetPose& pose,
                      const DepthIntrinsics& intrinsics, const ExtractionOptions& options) {
  return ReadPoseDepth(dataset, pose, intrinsics,
                       options.depth_unit ? &*options.depth_unit : nullptr);
}

}  // namespace

ExtractionResult ExtractDataset(const Dataset& dataset, const ExtractionOptions& options,
                                int keep_cloud_of) {
  ExtractionResult result;
  // The dataset's depth and laser streams. Without a laser stream every pose with a depth
  // frame gives its plane alone (planes-only correspondences, for lkcalib rig).
  const DatasetStream* depth_stream = dataset.Find(StreamKind::kDepth);
  const DatasetStream* laser_stream =
      options.planes_only ? nullptr : dataset.Find(StreamKind::kLaser);
  const bool planes_only = laser_stream == nullptr;
  DepthIntrinsics intrinsics = depth_stream ? depth_stream->depth : DepthIntrinsics();
  if (options.depth_unit) intrinsics = options.depth_unit->Intrinsics(intrinsics.depth_scale);
  const LaserGeometry geometry = laser_stream ? laser_stream->laser : LaserGeometry();
  result.correspondences.depth_camera = intrinsics;  // for rt-depth
  if (options.depth_correction) {
    // The corrected points are those of a unit with focal s fx and no offset (CorrectPoint).
    result.correspondences.depth_camera->fx *= options.depth_correction->scale;
    result.correspondences.depth_camera->fy *= options.depth_correction->scale;
  }
  // The poses with no ROI: the target searched for in each, then marked across the
  // capture (a segment that stays put is scenery), before any is extracted.
  std::optional<std::array<double, 2>> target_size = options.target_size;
  if (!target_size) target_size = dataset.target_size;
  std::vector<std::vector<TargetCandidate>> candidates(dataset.poses.size());
  std::vector<char> search(dataset.poses.size(), 0);
  for (size_t j = 0; j < dataset.poses.size(); ++j) {
    const DatasetPose& pose = dataset.poses[j];
    const std::string depth_file = dataset.DepthFile(pose);
    const std::string laser_file = dataset.LaserFile(pose);
    if (pose.roi || depth_file.empty() || (laser_file.empty() && !planes_only)) continue;
    search[j] = 1;
    candidates[j] = FindTargetCandidates(
        DepthFrame(dataset, pose, intrinsics, options), intrinsics,
        planes_only ? LaserScanRecord() : ReadLaserCsv(dataset.Path(laser_file), geometry),
        target_size, options.search, options.line);
  }
  MarkStaticCandidates(&candidates);
  for (size_t j = 0; j < dataset.poses.size(); ++j) {
    const DatasetPose& pose = dataset.poses[j];
    const std::string depth_file = dataset.DepthFile(pose);
    const std::string laser_file = dataset.LaserFile(pose);
    if (depth_file.empty() || (laser_file.empty() && !planes_only)) {  // one device only
      PoseExtraction skipped;
      skipped.id = pose.id;
      skipped.problem = depth_file.empty() ? "no depth frame" : "no laser scan";
      result.poses.push_back(std::move(skipped));
      continue;
    }
    const DepthImage depth = DepthFrame(dataset, pose, intrinsics, options);
    const LaserScanRecord scan =
        planes_only ? LaserScanRecord() : ReadLaserCsv(dataset.Path(laser_file), geometry);
    const std::optional<std::array<int, 2>> beams =
        pose.TargetBeams(options.use_ground_truth_beams);
    PoseExtraction extraction =
        search[j] ? SearchAndExtractPose(pose.id, depth, intrinsics, scan, beams, options,
                                         std::move(candidates[j]))
                  : ExtractPose(pose.id, depth, intrinsics, pose.roi, scan, beams, options);
    if (pose.id != keep_cloud_of) std::vector<Eigen::Vector3d>().swap(extraction.cloud);
    if (extraction.ok) result.correspondences.poses.push_back(extraction.observation);
    result.poses.push_back(std::move(extraction));
  }
  return result;
}

ExtractionOptions ParseExtractionOptions(const YAML::Node& node, const YamlContext& context,
                                         const std::string& field) {
  ExtractionOptions options;
  if (!node.IsDefined() || node.IsNull()) return options;
  if (!node.IsMap()) context.Fail(field, "a map of extraction options", node);
  static const std::set<std::string> kKeys = {
      "plane_threshold",   "ransac_iterations",      "ransac_sample_points", "laser_line_threshold",
      "project_onto_line", "use_ground_truth_beams", "laser_line_seed"};
  for (const auto& entry : node) {
    const std::string key = context.Key(entry.first, field);
    if (!kKeys.count(key)) context.Fail(field + "." + key, "unknown key");
  }
  auto at = [&field](const char* key) { return field + "." + key; };
  if (node["plane_threshold"])
    options.plane.distance_threshold =
        context.FiniteDouble(node["plane_threshold"], at("plane_threshold"));
  if (node["ransac_sample_points"])
    options.plane.ransac_sample_points =
        context.Integer(node["ransac_sample_points"], at("ransac_sample_points"));
  if (node["ransac_iterations"])
    options.plane.max_iterations =
        context.Integer(node["ransac_iterations"], at("ransac_iterations"));
  if (node["laser_line_threshold"])
    options.line.ransac_threshold =
        context.FiniteDouble(node["laser_line_threshold"], at("laser_line_threshold"));
  if (node["project_onto_line"])
    options.line.project_onto_line =
        context.Bool(node["project_onto_line"], at("project_onto_line"));
  if (node["use_ground_truth_beams"])
    options.use_ground_truth_beams =
        context.Bool(node["use_ground_truth_beams"], at("use_ground_truth_beams"));
  if (node["laser_line_seed"]) {
    const int seed = context.Integer(node["laser_line_seed"], at("laser_line_seed"));
    if (seed < 0) context.Fail(at("laser_line_seed"), "expected a non-negative integer");
    options.line.seed = static_cast<std::uint64_t>(seed);
  }
  std::string error;
  if (!options.Check(&error)) context.Fail(field, error);
  return options;
}

std::string FormatExtractionOptions(const ExtractionOptions& options) {
  return "{plane_threshold: " + RoundTrip(options.plane.distance_threshold) +
         ", ransac_iterations: " + std::to_string(options.plane.max_iterations) +
         ", ransac_sample_points: " + std::to_string(options.plane.ransac_sample_points) +
         ", laser_line_threshold: " + RoundTrip(options.line.ransac_threshold) +
         ", project_onto_line: " + (options.line.project_onto_line ? "true" : "false") +
         ", use_ground_truth_beams: " + (options.use_ground_truth_beams ? "true" : "false") +
         ", laser_line_seed: " + std::to_string(options.line.seed) + "}";
}

std::string ApplyDepthCorrectionFrom(const std::string& calibration_path,
                                     const std::string& method_name, const Dataset& dataset,
                                     const std::string& dataset_name, ExtractionOptions* options) {
  const CalibrationFile calibration = ReadCalibration(calibration_path);
  calibration.RequireDepthFrame("a depth correction");
  const CalibratedMethod& method = calibration.Method(method_name, "--depth-correction-method");
  if (!method.depth_correction) {
    throw InputError(calibration_path + ": methods." + method.name +
                     ".depth_correction: missing (only methods that estimate the depth "
                     "unit, rt-depth, write one)");
  }
  if (!method.depth_correction_determined) {
    throw InputError(calibration_path + ": methods." + method.name +
                     ".depth_correction.determined: false: the capture did not determine "
                     "the unit better than the spread of real units; recapture (more "
                     "distances and tilts) rather than apply it");
  }
  // The correction is relative to the nominal constants it was estimated with.
  const DepthIntrinsics& depth = dataset.Depth().depth;
  const double dataset_bf = depth.baseline * depth.fx;
  if (!(std::abs(method.baseline_focal - dataset_bf) <= 1e-6 * dataset_bf)) {
    std::ostringstream message;
    message << calibration_path << ": methods." << method.name
            << ".depth_correction.baseline_focal: " << method.baseline_focal << " m px, but "
            << dataset_name << " has depth_camera baseline x fx = " << dataset_bf
            << ": the correction belongs to other nominal constants";
    throw InputError(message.str());
  }
  options->depth_correction = method.depth_correction;
  options->depth_correction_baseline_focal = method.baseline_focal;
  std::ostringstream line;
  line << "depth correction from " << calibration_path << " (" << method.name << "): scale "
       << method.depth_correction->scale << ", disparity offset "
       << method.depth_correction->disparity_offset_px << " px\n";
  return line.str();
}

std::string FormatExtractionLines(const ExtractionResult& result) {
  std::ostringstream out;
  for (const PoseExtraction& pose : result.poses) {
    out << "pose " << std::setw(3) << pose.id << ": ";
    if (!pose.ok) {
      out << "skipped: " << pose.problem << "\n";
      if (pose.searched && pose.candidates.size() > 1)
        out << "          runner-up: " << DescribeCandidate(pose.candidates[1]) << "\n";
      continue;
    }
    out << std::fixed << std::setprecision(3) << "plane d " << pose.plane.plane_in_depth.distance
        << " m, inliers " << std::setprecision(2) << 100 * pose.plane.inlier_ratio << " %, rms "
        << std::setprecision(1) << 1000 * pose.plane.rms << " mm";
    if (pose.observation.points_in_laser.empty())
      out << "; no laser\n";
    else
      out << "; laser beams " << pose.line.beams[0] << "-" << pose.line.beams[1] << ", "
          << pose.line.points.size() << " points, line rms " << 1000 * pose.line.rms << " mm\n";
    if (pose.searched) {
      const std::array<int, 4>& box = *pose.found_box;
      out << "          found without an ROI, box [" << box[0] << ", " << box[1] << ", " << box[2]
          << ", " << box[3] << "]: " << DescribeCandidate(pose.candidates[0]) << "\n";
      out << "          runner-up: "
          << (pose.candidates.size() > 1 ? DescribeCandidate(pose.candidates[1]) : "none") << "\n";
    }
  }
  return out.str();
}

ExtractionResult ExtractDatasetToFile(const std::string& dataset_folder, const std::string& out,
                                      ExtractionOptions options,
                                      const std::string& depth_correction_file,
                                      const std::string& depth_correction_method,
                                      std::ostream& log) {
  const Dataset dataset = ReadDataset(dataset_folder);
  if (!depth_correction_file.empty()) {
    log << ApplyDepthCorrectionFrom(depth_correction_file, depth_correction_method, dataset,
                                    dataset_folder, &options);
  }
  std::string error;
  if (!options.Check(&error)) throw InputError("extraction options: " + error);
  ExtractionResult result = ExtractDataset(dataset, options);
  log << FormatExtractionLines(result);
  if (result.correspondences.poses.empty()) {
    throw InputError(dataset_folder + (dataset.Find(StreamKind::kLaser)
                                           ? ": poses: no pose gave both a plane and a laser line"
                                           : ": poses: no pose gave a plane"));
  }
  WriteCorrespondences(out, result.correspondences);
  log << "wrote " << out << " (" << result.correspondences.poses.size() << " of "
      << result.poses.size() << " poses)\n";
  return result;
}

}  // namespace lkcalib
