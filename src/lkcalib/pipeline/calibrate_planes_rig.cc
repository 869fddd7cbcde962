#include "lkcalib/pipeline/calibrate_planes_rig.h"

#include <cmath>
#include <map>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/common/format.h"
#include "lkcalib/eval/rig_report.h"
#include "lkcalib/eval/yaml_numbers.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/depth_unit_file.h"
#include "lkcalib/io/geometry_yaml.h"

namespace lkcalib {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

std::vector<UnitPlanePair> PairsOf(const CorrespondenceSet& depth, const CorrespondenceSet& color) {
  std::map<int, const PoseObservation*> color_by_id;
  for (const PoseObservation& pose : color.poses) color_by_id[pose.id] = &pose;
  std::vector<UnitPlanePair> pairs;
  for (const PoseObservation& pose : depth.poses) {
    const auto found = color_by_id.find(pose.id);
    if (found == color_by_id.end()) continue;
    pairs.push_back({pose.id, pose.plane_in_camera, pose.plane_covariance,
                     found->second->plane_in_camera, found->second->plane_covariance});
  }
  return pairs;
}

std::string Sigma(double variance, double scale, int digits) {
  return Fixed(scale * std::sqrt(std::max(variance, 0.0)), digits);
}

std::string Report(const PlanesRigSolution& s, const PlanesRigRequest& request) {
  const UnitRegistration& r = s.registration;
  const Eigen::Matrix<double, 9, 9>& c = r.covariance;
  std::ostringstream out;
  out << "rig without a laser: " << r.poses.size() << " poses in both cameras (" << s.depth_poses
      << " depth, " << s.color_poses << " colour), " << r.rejected.size()
      << " left out; unit model " << UnitModelName(r.model) << ", "
      << (r.weighted ? "each pose weighted by its planes' covariance (variance factor " +
                           Fixed(r.variance_factor, 2) + ")"
                     : "every pose alike (a file without plane covariances)")
      << "\n";
  const Eigen::Vector3d w = LogRotation(r.camera_from_depth.rotation);
  out << "camera_from_depth: rotation " << Fixed(w.norm() * kRadToDeg, 3) << " deg, t ["
      << Fixed(1e3 * r.camera_from_depth.translation.x(), 1) << ", "
      << Fixed(1e3 * r.camera_from_depth.translation.y(), 1) << ", "
      << Fixed(1e3 * r.camera_from_depth.translation.z(), 1) << "] mm; 1-sigma "
      << Sigma(c.topLeftCorner<3, 3>().trace(), kRadToDeg, 3) << " deg, "
      << Sigma(c.block<3, 3>(3, 3).trace(), 1e3, 1) << " mm\n";
  if (r.model != UnitModel::kNone) {
    out << "depth unit: focal scale " << Fixed(r.correction.focal_scale, 5) << " +- "
        << Sigma(c(6, 6), 1.0, 5) << ", disparity scale " << Fixed(r.correction.disparity_scale, 5)
        << " +- " << Sigma(c(7, 7), 1.0, 5) << ", inverse depth offset "
        << Fixed(r.correction.inverse_depth_offset, 5) << " +- " << Sigma(c(8, 8), 1.0, 5)
        << " 1/m";
    if (s.baseline_focal > 0.0)
      out << " (rt-depth: s " << Fixed(r.correction.focal_scale, 5) << ", delta "
          << Fixed(r.correction.DisparityOffsetPx(s.baseline_focal), 3) << " px)";
    out << "\n";
  }
  for (const UnitPairCheck& pose : r.rejected) {
    out << "left out pose " << pose.id << ": its planes " << Fixed(pose.angle * kRadToDeg, 2)
        << " deg and " << Fixed(1e3 * pose.distance, 1) << " mm apart, " << Fixed(pose.z, 1)
        << " sigmas from the others (" << PValueText(pose.p) << ")\n";
  }
  if (s.given) {
    out << "given camera_from_depth (" << request.camera_from_depth->source
        << ") - ours: " << Fixed(s.given->rotation_deg(), 3) << " deg / "
        << Fixed(s.given->translation_mm(), 1) << " mm, chi2 " << Fixed(s.given->chi2, 1)
        << " on 6, " << PValueText(s.given->p) << "\n";
  }
  out << s.verdict << "\n";
  return out.str();
}

std::string Verdict(const PlanesRigSolution& s, const PlanesRigRequest& request) {
  std::string text;
  if (!s.given) {
    text = "camera_from_depth and the unit from the planes alone: no link given to test";
  } else if (s.given->agrees) {
    text = "the given camera_from_depth (" + request.camera_from_depth->source +
           ") agrees with the planes within their uncertainty and its own";
  } else {
    text = "the given camera_from_depth (" + request.camera_from_depth->source +
           ") differs from what the planes say beyond their uncertainty and its own";
  }
  int worst = -1;
  double worst_z = 0.0;
  for (const UnitPairCheck& pose : s.registration.poses) {
    if (pose.z > worst_z) worst_z = pose.z, worst = pose.id;
  }
  if (worst >= 0 && worst_z > 3.0 * 1.538)
    text += "; pose " + std::to_string(worst) + " is the furthest from the others (" +
            Fixed(worst_z, 1) + " of its sigma)";
  return text;
}

}  // namespace

PlanesRigSolution CalibratePlanesRig(const PlanesRigRequest& request,
                                     const CorrespondenceSet& depth, const CorrespondenceSet& color,
                                     std::ostream& out) {
  if (!request.depth_unit_out.empty() && request.depth_unit.empty()) {
    throw InputError("--depth-unit-out: expected --depth-unit, the unit " + request.depth_file +
                     "'s planes were made with, to correct");
  }
  std::optional<DepthUnit> unit;
  PlanesRigSolution solution;
  solution.baseline_focal = NominalBaselineFocal(depth);
  if (!request.depth_unit.empty()) {
    unit = ReadDepthUnitOfPlanes(request.depth_unit, depth, request.depth_file);
    solution.baseline_focal = -1.0 / (8.0 * unit->c1);
  }
  solution.depth_poses = static_cast<int>(depth.poses.size());
  solution.color_poses = static_cast<int>(color.poses.size());
  UnitRegistrationOptions options;
  options.model = request.model;
  solution.registration = RegisterDepthUnit(PairsOf(depth, color), options,
                                            request.depth_file + " and " + request.color_file);
  if (request.camera_from_depth) {
    const GivenLink& given = *request.camera_from_depth;
    const Matrix6d ours = solution.registration.covariance.topLeftCorner<6, 6>();
    solution.given = CompareLinks(given.transform, solution.registration.camera_from_depth,
                                  ours + given.covariance, request.significance);
  }
  solution.verdict = Verdict(solution, request);
  out << Report(solution, request);
  // Everything formatted before anything is written.
  const std::string yaml = FormatPlanesRigYaml(solution, request);
  if (!request.depth_unit_out.empty()) {
    const UnitCorrection& c = solution.registration.correction;
    DepthUnit corrected =
        RescaledUnit(*unit, c.focal_scale, c.disparity_scale, c.inverse_depth_offset);
    corrected.source = "lkcalib rig (unit model " + std::string(UnitModelName(request.model)) +
                       ") from " + request.depth_file + " and " + request.color_file + ", on " +
                       request.depth_unit;
    WriteDepthUnit(request.depth_unit_out, corrected);
    out << "wrote " << request.depth_unit_out << "\n";
  }
  if (!request.out.empty()) {
    WriteFileAtomically(request.out, yaml);
    out << "wrote " << request.out << "\n";
  }
  return solution;
}

std::string FormatPlanesRigYaml(const PlanesRigSolution& s, const PlanesRigRequest& request) {
  const UnitRegistration& r = s.registration;
  std::ostringstream out;
  out << "format: " << kRigFormat << "\n";
  out << "depth_correspondences: \"" << YamlEscape(request.depth_file) << "\"\n";
  out << "color_correspondences: \"" << YamlEscape(request.color_file) << "\"\n";
  out << "# Planes only (no laser): camera_from_depth and the depth unit's correction from the\n"
         "# boards both cameras saw (p_camera = R p_depth + t).\n";
  out << "camera_from_depth: " << FormatTransform(r.camera_from_depth) << "\n";
  out << "unit_model: " << UnitModelName(r.model) << "\n";
  out << "# true 1/z = disparity_scale / z_measured + inverse_depth_offset; fx, fy times "
         "focal_scale\n";
  out << "depth_unit_correction: {focal_scale: " << RoundTrip(r.correction.focal_scale)
      << ", disparity_scale: " << RoundTrip(r.correction.disparity_scale)
      << ", inverse_depth_offset_per_m: " << RoundTrip(r.correction.inverse_depth_offset);
  if (s.baseline_focal > 0.0)
    out << ", rt_depth: {scale: " << RoundTrip(r.correction.focal_scale)
        << ", disparity_offset_px: " << RoundTrip(r.correction.DisparityOffsetPx(s.baseline_focal))
        << "}";
  out << "}\n";
  out << "depth_unit: {given: \"" << YamlEscape(request.depth_unit) << "\", corrected: \""
      << YamlEscape(request.depth_unit_out) << "\"}\n";
  out << "covariance_order: [rx, ry, rz, tx, ty, tz, s, alpha, beta]   # rotation vector in the "
         "colour camera's frame (rad), t (m), the correction's three\n";
  const Eigen::Matrix<double, 9, 9, Eigen::RowMajor> covariance = r.covariance;
  out << "covariance: " << List(Eigen::Map<const Eigen::Matrix<double, 81, 1>>(covariance.data()))
      << "\n";
  out << "std_dev: "
      << List(Eigen::Matrix<double, 9, 1>(r.covariance.diagonal().cwiseMax(0.0).cwiseSqrt()))
      << "\n";
  out << "weighting: {per_pose_covariance: " << (r.weighted ? "true" : "false")
      << ", variance_factor: " << RoundTrip(r.variance_factor)
      << ", normal_sigma: " << RoundTrip(r.normal_sigma)
      << ", distance_sigma_m: " << RoundTrip(r.distance_sigma) << ", dof: " << r.dof << "}\n";
  out << "poses: {depth: " << s.depth_poses << ", color: " << s.color_poses
      << ", both: " << r.poses.size() << "}\n";
  out << "iterations: " << r.iterations << "\n";
  out << "given:";
  if (!s.given) out << " []";
  out << "\n";
  if (s.given) {
    out << "  - link: camera_from_depth\n";
    out << "    file: \"" << YamlEscape(request.camera_from_depth->source) << "\"\n";
    out << "    camera_from_depth: " << FormatTransform(request.camera_from_depth->transform)
        << "\n";
    out << "    against_its_data: {rotation_deg: " << RoundTrip(s.given->rotation_deg())
        << ", translation_mm: " << RoundTrip(s.given->translation_mm())
        << ", delta: " << List(s.given->delta) << ", chi2: " << RoundTrip(s.given->chi2)
        << ", dof: 6, p: " << RoundTrip(s.given->p)
        << ", agrees: " << (s.given->agrees ? "true" : "false") << "}\n";
  }
  out << "rejected:";
  if (r.rejected.empty()) out << " []";
  out << "   # poses whose planes disagree with the fit of the others (z, p of z^2/3 on F)\n";
  for (const UnitPairCheck& pose : r.rejected) {
    out << "  - {id: " << pose.id << ", angle_deg: " << RoundTrip(pose.angle * kRadToDeg)
        << ", distance_mm: " << RoundTrip(1e3 * pose.distance) << ", z: " << RoundTrip(pose.z)
        << ", p: " << RoundTrip(pose.p) << "}\n";
  }
  out << "pose_checks:   # z: sqrt(r^T W r) over the variance factor, 3 degrees of freedom\n";
  for (const UnitPairCheck& pose : r.poses) {
    out << "  - {id: " << pose.id << ", angle_deg: " << RoundTrip(pose.angle * kRadToDeg)
        << ", distance_mm: " << RoundTrip(1e3 * pose.distance) << ", z: " << RoundTrip(pose.z)
        << "}\n";
  }
  out << "verdict: \"" << YamlEscape(s.verdict) << "\"\n";
  return out.str();
}

}  // namespace lkcalib
