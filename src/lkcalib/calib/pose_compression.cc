#include "lkcalib/calib/pose_compression.h"

#include <Eigen/QR>
#include <algorithm>

namespace lkcalib {

CompressedPose CompressPose(const PoseObservation& pose) {
  const Eigen::Index n = static_cast<Eigen::Index>(pose.points_in_laser.size());
  Eigen::MatrixX3d points(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    points.row(i) << pose.points_in_laser[i].x(), pose.points_in_laser[i].y(), 1.0;
  }
  const Eigen::HouseholderQR<Eigen::MatrixX3d> qr(points);
  const Eigen::Index rows = std::min<Eigen::Index>(n, 3);
  CompressedPose compressed;
  compressed.r_factor.topRows(rows) =
      qr.matrixQR().topRows(rows).triangularView<Eigen::Upper>().toDenseMatrix();
  // Q^T 1 is the first `rows` entries of the Householder reflections applied to 1.
  Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
  ones.applyOnTheLeft(qr.householderQ().transpose());
  compressed.projected_ones.head(rows) = ones.head(rows);
  compressed.normal = pose.plane_in_camera.normal;
  compressed.distance = pose.plane_in_camera.distance;
  const double d = compressed.distance;
  compressed.constant =
      std::max(0.0, d * d * (static_cast<double>(n) - compressed.projected_ones.squaredNorm()));
  return compressed;
}

}  // namespace lkcalib
