#include "lkcalib/pipeline/plan_capture.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <vector>

#include "lkcalib/calib/pose_planning.h"
#include "lkcalib/common/error.h"
#include "lkcalib/io/calibration.h"
#include "lkcalib/io/correspondences.h"
#include "lkcalib/pipeline/capture_guide.h"

namespace lkcalib {

void PlanCapture(const PlanCaptureOptions& options, std::ostream& out) {
  PlanningSetup setup;
  setup.board_width = options.board[0];
  setup.board_height = options.board[1];
  if (!(setup.board_width > 0.05 && setup.board_height > 0.05))
    throw InputError("--board: expected a width and height above 0.05 m");
  if (options.image[0] < 16 || options.image[1] < 16)
    throw InputError("--image: expected a width and height of 16 px or more");
  if (options.count < 1) throw InputError("--count: expected 1 or more");
  std::vector<PoseObservation> poses;
  bool principal_point = false;
  if (!options.correspondences.empty() && options.poses != 0) {
    const CorrespondenceSet set = ReadCorrespondences(options.correspondences);
    poses = set.poses;
    if (options.poses > static_cast<int>(poses.size())) {
      throw InputError(options.correspondences + ": poses: " + std::to_string(poses.size()) +
                       " poses, --poses asks for the first " + std::to_string(options.poses));
    }
    if (options.poses > 0) poses.resize(options.poses);
    if (set.depth_camera) {
      SetPlanningPinhole(*set.depth_camera, &setup.depth);
      principal_point = true;
    }
  }
  setup.depth.width = options.image[0];
  setup.depth.height = options.image[1];
  if (!principal_point) {
    setup.depth.cx = 0.5 * (setup.depth.width - 1);
    setup.depth.cy = 0.5 * (setup.depth.height - 1);
  }
  std::string source;
  RigidTransform estimate;
  if (!options.rig.empty()) {
    const CalibrationFile calibration = ReadCalibration(options.rig);
    calibration.RequireDepthFrame("plan");
    estimate = calibration.Method(options.method, "--method").depth_from_laser;
    source = options.rig + " (" + options.method + ")";
  } else {
    estimate = PlanningEstimate(poses, &source);
  }
  const double range_sigma = UseObservedRangeNoise(poses, estimate, &setup);
  const int count = options.poses == 0 && options.count == 1 ? 20 : options.count;
  out << "estimate: " << source << "; laser range sigma " << std::fixed << std::setprecision(1)
      << 1000 * range_sigma << " mm at 2 m (the URG-04LX's, or the residuals' RMS when larger)\n";
  const double target = options.poses == 0 ? options.target_sigma_mm : 0;
  double rotation = 0, translation = 0, scale_sd = 0, offset_sd = 0;
  std::vector<PlanStep> steps;
  bool determined = false;
  const bool unit = options.model == "rt-depth";
  if (unit) {
    const Eigen::Matrix<double, 8, 8> information = CaptureUnitInformation(poses, estimate, setup);
    determined = UnitSigmasOf(information, &rotation, &translation, &scale_sd, &offset_sd);
    steps = PlanPosesWithUnit(information, estimate, setup, count, target);
  } else {
    const Eigen::Matrix<double, 6, 6> information = CaptureInformation(poses, estimate, setup);
    determined = SigmasOf(information, &rotation, &translation);
    steps = PlanPoses(information, estimate, setup, count, target);
  }
  const auto unit_text = [unit](double scale, double offset) {
    std::ostringstream text;
    if (unit && std::isfinite(scale) && std::isfinite(offset)) {
      text << std::fixed << std::setprecision(2) << ", unit scale " << 100 * scale << " %, offset "
           << std::setprecision(3) << offset << " px";
    } else if (unit) {
      text << ", the unit not yet determined";
    }
    return text.str();
  };
  if (determined) {
    out << std::fixed << std::setprecision(3) << "now, " << poses.size()
        << " poses: 1-sigma rotation " << rotation << " deg, translation " << std::setprecision(1)
        << translation << " mm" << unit_text(scale_sd, offset_sd) << "\n";
  } else {
    out << "now, " << poses.size() << " poses: the "
        << (unit ? "extrinsic and the depth unit are" : "extrinsic is") << " not yet determined\n";
  }
  if (steps.empty())
    throw InputError("plan: no candidate pose has the whole board in the depth view");
  for (size_t i = 0; i < steps.size(); ++i) {
    out << "pose " << poses.size() + i + 1 << ": " << steps[i].instruction;
    if (std::isfinite(steps[i].translation_sigma_mm)) {
      out << std::fixed << std::setprecision(3) << "; after it 1-sigma rotation "
          << steps[i].rotation_sigma_deg << " deg, translation " << std::setprecision(1)
          << steps[i].translation_sigma_mm << " mm"
          << unit_text(steps[i].scale_sd, steps[i].offset_sd_px) << "\n";
    } else {
      out << "; after it not yet determined (each pose gives 2 equations on the "
          << (unit ? "8" : "6") << " unknowns)\n";
    }
  }
}

}  // namespace lkcalib
