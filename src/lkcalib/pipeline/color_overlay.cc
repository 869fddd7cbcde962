#include "lkcalib/pipeline/color_overlay.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <map>
#include <opencv2/imgproc.hpp>

#include "lkcalib/common/error.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/calibration.h"
#include "lkcalib/io/camera_info_yaml.h"
#include "lkcalib/io/correspondences.h"
#include "lkcalib/io/dataset.h"
#include "lkcalib/io/dataset_files.h"
#include "lkcalib/io/png.h"
#include "lkcalib/pipeline/extract_color.h"

namespace lkcalib {

OverlayStats DrawLaserOverlay(const LaserScanRecord& scan, const RigidTransform& camera_from_laser,
                              const PinholeCamera& camera, const Plane* board_in_camera,
                              ColorImage* image) {
  OverlayStats stats;
  cv::Mat picture(image->height, image->width, CV_8UC3, image->rgb.data());
  for (size_t k = 0; k < scan.ranges.size(); ++k) {
    if (!scan.ranges[k]) continue;
    const double range = *scan.ranges[k], angle = scan.angles[k];
    const Eigen::Vector3d in_camera =
        camera_from_laser * Eigen::Vector3d(range * std::cos(angle), range * std::sin(angle), 0.0);
    if (in_camera.z() <= 0.05) continue;
    const Eigen::Vector2d pixel = camera.Project(in_camera);
    if (!(pixel.x() >= 0 && pixel.y() >= 0 && pixel.x() <= image->width - 1 &&
          pixel.y() <= image->height - 1))
      continue;
    // The model folds over far outside its calibrated field: a pixel that does not map
    // back to the point's ray is not drawn.
    const std::optional<Eigen::Vector3d> ray = camera.Unproject(pixel);
    if (!ray || (ray->normalized() - in_camera.normalized()).norm() > 1e-3) continue;
    ++stats.drawn;
    const cv::Point centre(static_cast<int>(std::lround(pixel.x())),
                           static_cast<int>(std::lround(pixel.y())));
    const double distance =
        board_in_camera ? std::abs(board_in_camera->SignedDistance(in_camera)) : 1.0;
    if (distance > 0.05) {
      cv::circle(picture, centre, 1, cv::Scalar(40, 90, 255), cv::FILLED, cv::LINE_AA);  // RGB
      continue;
    }
    if (distance <= 0.01) ++stats.on_board;
    // Green (0, 220, 0) within 1 cm, to yellow at 3 cm, to red at 5 cm.
    const double f = std::clamp((distance - 0.01) / 0.04, 0.0, 1.0);
    const cv::Scalar colour(255 * std::min(1.0, 2 * f), 220 * std::min(1.0, 2 * (1 - f)), 0);
    cv::circle(picture, centre, 3, colour, cv::FILLED, cv::LINE_AA);
  }
  return stats;
}

void WriteLaserOverlays(const OverlayRequest& request, std::ostream& log) {
  const Dataset dataset = ReadDataset(request.dataset);
  const CalibrationFile calibration = ReadCalibration(request.calibration);
  if (calibration.parent_frame != "camera")
    throw InputError(request.calibration + ": parent_frame: expected camera (camera_from_laser, " +
                     "from extract --camera color), got " + calibration.parent_frame);
  const RigidTransform camera_from_laser =
      calibration.Method(request.method, "--method").depth_from_laser;
  ColorExtractionOptions options;
  if (!request.intrinsics.empty())
    options.intrinsics = ReadCameraInfoYaml(request.intrinsics).camera;
  const PinholeCamera camera = ColorIntrinsics(dataset, options);
  std::map<int, Plane> planes;
  if (!request.correspondences.empty()) {
    const CorrespondenceSet set = ReadCorrespondences(request.correspondences);
    if (set.CameraFrame() != "camera")
      throw InputError(request.correspondences +
                       ": frame_plane: expected camera (the colour camera's board planes)");
    for (const PoseObservation& pose : set.poses) planes[pose.id] = pose.plane_in_camera;
  }
  const DatasetStream& color = *dataset.Find(StreamKind::kColor);
  const DatasetStream* laser = dataset.Find(StreamKind::kLaser);
  if (!laser) throw InputError(dataset.Path("dataset.yaml") + ": streams: expected a laser stream");
  std::filesystem::create_directories(request.out);
  int written = 0;
  for (const DatasetPose& pose : dataset.poses) {
    if (!pose.Has(color.name) || dataset.LaserFile(pose).empty()) continue;
    ColorImage image = ReadColorPng(dataset.Path(pose.File(color.name)));
    const LaserScanRecord scan = ReadLaserCsv(dataset.Path(dataset.LaserFile(pose)), laser->laser);
    const auto plane = planes.find(pose.id);
    const OverlayStats stats = DrawLaserOverlay(
        scan, camera_from_laser, camera, plane == planes.end() ? nullptr : &plane->second, &image);
    char name[32];
    std::snprintf(name, sizeof(name), "%03d.png", pose.id);
    const std::string path = (std::filesystem::path(request.out) / name).string();
    WriteFileAtomically(path, EncodeRgbPng(image.width, image.height, image.rgb));
    log << "pose " << std::setw(3) << pose.id << ": " << stats.drawn
        << " laser points in the image";
    if (plane != planes.end()) log << ", " << stats.on_board << " within 1 cm of the board plane";
    log << " -> " << path << "\n";
    ++written;
  }
  if (written == 0)
    throw InputError(request.dataset + ": poses: no pose has both a colour frame and a scan");
}

}  // namespace lkcalib
