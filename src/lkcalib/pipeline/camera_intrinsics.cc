#include "lkcalib/pipeline/camera_intrinsics.h"

#include <iomanip>

#include "lkcalib/common/error.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/camera_info_yaml.h"
#include "lkcalib/io/dataset.h"
#include "lkcalib/io/png.h"
#include "lkcalib/pipeline/extract_color.h"

namespace lkcalib {

IntrinsicsResult CalibrateDatasetIntrinsics(const CameraIntrinsicsRequest& request,
                                            std::ostream& log) {
  if (request.model != "pinhole" && request.model != "fisheye")
    throw InputError("--model: expected pinhole or fisheye, got '" + request.model + "'");
  const Dataset dataset = ReadDataset(request.dataset);
  const DatasetStream* color = dataset.Find(StreamKind::kColor);
  if (!color) throw InputError(dataset.Path("dataset.yaml") + ": streams: expected a color stream");
  const BoardTarget target = ResolveTarget(request.target, request.dataset);
  std::vector<BoardDetection> detections;
  std::vector<int> ids;
  for (const DatasetPose& pose : dataset.poses) {
    if (!pose.Has(color->name)) continue;
    const std::string file = dataset.Path(pose.File(color->name));
    const ColorImage image = ReadColorPng(file);
    if (image.width != color->camera.width || image.height != color->camera.height)
      throw InputError(file + ": size: expected " + std::to_string(color->camera.width) + "x" +
                       std::to_string(color->camera.height) + " as the stream's");
    BoardDetection detection = DetectBoard(image, target, request.corner_window_px);
    log << "pose " << std::setw(3) << pose.id << ": "
        << (detection.found ? std::to_string(detection.ids.size()) + " board points"
                            : "skipped: " + detection.problem)
        << "\n";
    if (!detection.found) continue;
    detections.push_back(std::move(detection));
    ids.push_back(pose.id);
  }
  const LensDistortion model =
      request.model == "fisheye" ? LensDistortion::kEquidistant : LensDistortion::kBrownConrady;
  IntrinsicsResult result = CalibrateIntrinsics(detections, ids, target, color->camera.width,
                                                color->camera.height, model, request.dataset);
  log << FormatIntrinsics(result);
  WriteFileAtomically(request.out, FormatCameraInfoYaml(request.camera_name, result.camera));
  log << "wrote " << request.out << " (camera_info YAML, " << ToString(result.camera.distortion)
      << ")\n";
  return result;
}

}  // namespace lkcalib
