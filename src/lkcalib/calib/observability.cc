#include "lkcalib/calib/observability.h"

#include <Eigen/SVD>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "lkcalib/calib/solvers/linear.h"
#include "lkcalib/common/error.h"

namespace lkcalib {
namespace {

// The frame axis nearest a direction ("y"), or with `others` the two axes across it
// ("x and z"): what a prior must pin for a degenerate direction.
std::string AxisNames(const Eigen::Vector3d& direction, bool others) {
  int axis = 0;
  direction.cwiseAbs().maxCoeff(&axis);
  static const char* kAxes[] = {"x", "y", "z"};
  if (!others) return kAxes[axis];
  return std::string(kAxes[(axis + 1) % 3 < (axis + 2) % 3 ? (axis + 1) % 3 : (axis + 2) % 3]) +
         " and " + kAxes[(axis + 1) % 3 < (axis + 2) % 3 ? (axis + 2) % 3 : (axis + 1) % 3];
}

std::string FormatDirection(const Eigen::Vector3d& direction) {
  // Sign fixed so the largest component is positive: the same direction prints the same.
  Eigen::Index largest = 0;
  direction.cwiseAbs().maxCoeff(&largest);
  const Eigen::Vector3d v = direction(largest) < 0 ? Eigen::Vector3d(-direction) : direction;
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << "[" << v.x() << ", " << v.y() << ", " << v.z()
      << "]";
  return out.str();
}

std::string Prefix(const ObservabilityOptions& options) {
  return (options.source.empty() ? std::string("poses") : options.source) + ": ";
}

constexpr double kPi = 3.14159265358979323846;

}  // namespace

ObservabilityReport CheckObservability(const std::vector<PoseObservation>& observations,
                                       const ObservabilityOptions& options) {
  const int m = static_cast<int>(observations.size());
  if (m < LinearSolver::kMinPoses) {
    std::ostringstream message;
    message << Prefix(options) << "poses: " << m << " usable poses, at least "
            << LinearSolver::kMinPoses
            << " needed (each laser segment gives 2 equations on the 9 entries of H, Eq. 5)";
    throw InputError(message.str());
  }
  for (const PoseObservation& pose : observations) {
    // Largest distance from the first point: between half the segment's length and all of it.
    double length = 0.0;
    for (const Eigen::Vector2d& point : pose.points_in_laser) {
      length = std::max(length, (point - pose.points_in_laser.front()).norm());
    }
    if (length < options.min_segment_length) {
      std::ostringstream message;
      message << Prefix(options) << "pose " << pose.id << ": laser_points span " << length
              << " m, expected a segment of at least " << options.min_segment_length << " m";
      throw InputError(message.str());
    }
  }

  Eigen::MatrixX3d normals(m, 3);
  for (int j = 0; j < m; ++j) normals.row(j) = observations[j].plane_in_camera.normal.transpose();
  const Eigen::JacobiSVD<Eigen::MatrixX3d> svd(normals, Eigen::ComputeFullV);
  ObservabilityReport report;
  report.normal_singular_values = svd.singularValues() / std::sqrt(static_cast<double>(m));
  report.normal_directions = svd.matrixV();

  const double threshold = std::sin(options.min_normal_spread_deg * kPi / 180.0);
  const double spread2_deg = std::asin(std::min(1.0, report.normal_singular_values(1))) * 180 / kPi;
  const double spread3_deg = std::asin(std::min(1.0, report.normal_singular_values(2))) * 180 / kPi;
  if (report.normal_singular_values(1) < threshold) {
    std::ostringstream message;
    message << Prefix(options) << "plane normals are nearly parallel (rms spread " << std::fixed
            << std::setprecision(2) << spread2_deg << " deg < " << options.min_normal_spread_deg
            << " deg about " << FormatDirection(report.normal_directions.col(0))
            << "): unobservable are the translation along "
            << FormatDirection(report.normal_directions.col(1)) << " and "
            << FormatDirection(report.normal_directions.col(2))
            << " (frame of the planes) and the rotation about the common normal; tilt the target "
               "differently between poses";
    throw InputError(message.str());
  }
  if (report.normal_singular_values(2) < threshold) {
    const Eigen::Vector3d a = report.normal_directions.col(2);
    std::ostringstream message;
    message << Prefix(options) << "plane normals do not span 3-D (all within " << std::fixed
            << std::setprecision(2) << spread3_deg
            << " deg rms of perpendicular to a = " << FormatDirection(a)
            << ", frame of the planes; need > " << options.min_normal_spread_deg
            << " deg): unobservable are the translation along a and the tilts of the scan plane "
               "that move the laser points along a; tilt the target towards and away from a too, "
               "or give calibrate --prior FILE (lkcalib-prior/1) with small sigma_t_m along "
            << AxisNames(a, false) << " and small sigma_rot_deg about " << AxisNames(a, true)
            << " (a measured height, a level mount)";
    throw InputError(message.str());
  }
  return report;
}

}  // namespace lkcalib
