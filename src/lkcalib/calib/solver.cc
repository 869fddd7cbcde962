#include "lkcalib/calib/solver.h"

#include <cmath>
#include <sstream>

#include "lkcalib/common/format.h"

namespace lkcalib {

std::string RobustLoss::ToString() const {
  switch (kind) {
    case Kind::kHuber:
      return "huber:" + RoundTrip(scale);
    case Kind::kCauchy:
      return "cauchy:" + RoundTrip(scale);
    case Kind::kNone:
      break;
  }
  return "none";
}

std::optional<RobustLoss> RobustLoss::Parse(const std::string& text, std::string* error) {
  RobustLoss loss;
  if (text == "none") return loss;
  const size_t colon = text.find(':');
  const std::string name = text.substr(0, colon);
  if (name == "huber") {
    loss.kind = Kind::kHuber;
  } else if (name == "cauchy") {
    loss.kind = Kind::kCauchy;
  }
  if (loss.kind != Kind::kNone && colon != std::string::npos) {
    const std::string scale = text.substr(colon + 1);
    std::istringstream in(scale);
    in >> loss.scale;
    if (!scale.empty() && in && in.eof() && std::isfinite(loss.scale) && loss.scale > 0) {
      return loss;
    }
  }
  *error =
      "expected 'none', 'huber:SCALE' or 'cauchy:SCALE' with SCALE > 0 metres, got '" + text + "'";
  return std::nullopt;
}

std::vector<PoseObservation> CorrectedObservations(const std::vector<PoseObservation>& observations,
                                                   const SolverResult& result) {
  std::vector<PoseObservation> corrected = observations;
  if (!result.depth_correction) return corrected;
  const DepthUnitResult& unit = *result.depth_correction;
  for (PoseObservation& pose : corrected) {
    pose.plane_in_camera = CorrectPlane(pose.plane_in_camera, unit.correction, unit.baseline_focal);
  }
  return corrected;
}

bool SolverOptions::Check(std::string* error) const {
  if (max_iterations <= 0) {
    *error = "max_iterations must be positive";
    return false;
  }
  if (!(function_tolerance >= 0.0) || !(gradient_tolerance >= 0.0) ||
      !(parameter_tolerance >= 0.0)) {
    *error = "tolerances must be non-negative numbers";
    return false;
  }
  if (loss.enabled() && !(loss.scale > 0.0 && std::isfinite(loss.scale))) {
    *error = "loss: expected a positive finite scale";
    return false;
  }
  if (!(depth_unit.baseline_focal >= 0.0) || !std::isfinite(depth_unit.baseline_focal) ||
      !(depth_unit.max_scale_sd > 0.0) || !(depth_unit.max_offset_sd_px > 0.0)) {
    *error = "depth_unit: expected baseline_focal >= 0 and positive standard deviation bounds";
    return false;
  }
  return true;
}

}  // namespace lkcalib
