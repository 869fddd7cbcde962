// PCL's plane model (pcl::SampleConsensusModelPlane<PointXYZ>, the model of the paper's
// SACSegmentation with SACMODEL_PLANE) with its RANSAC inlier count done without a
// temporary per point. PCL's count (countWithinDistanceStandard, the one Debian's build
// of PCL 1.13 runs: it is built without SSE4.1 and AVX) makes an Eigen::Vector4f (x, y, z,
// 1) for each point, stored one float at a time and read back as one vector: a failed
// store forwarding each point, about 10 ns, a fifth of a simulated trial. The count here
// is the same arithmetic on the same floats: (a x + c z) + (b y + d), the order of Eigen's
// SSE sum of a four-vector's products, its absolute value compared in double with
// threshold. Everything else of the model and of RandomSampleConsensus is PCL's.
// tests/extraction/pcl_plane_model_test.cc checks the count against PCL's own.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/sac_model_plane.h>

#include <cmath>
#include <cstddef>

namespace lkcalib {

class PclPlaneModel : public pcl::SampleConsensusModelPlane<pcl::PointXYZ> {
 public:
  using Ptr = pcl::shared_ptr<PclPlaneModel>;
  PclPlaneModel(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, bool random)
      : pcl::SampleConsensusModelPlane<pcl::PointXYZ>(cloud, random) {}
  PclPlaneModel(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, const pcl::Indices& indices,
                bool random)
      : pcl::SampleConsensusModelPlane<pcl::PointXYZ>(cloud, indices, random) {}

  std::size_t countWithinDistance(const Eigen::VectorXf& coefficients,
                                  const double threshold) const override {
    if (!isModelValid(coefficients)) return 0;  // as PCL's (which also logs an error)
    const float a = coefficients[0], b = coefficients[1], c = coefficients[2],
                d = coefficients[3];  // d x 1 = d
    const pcl::PointXYZ* const points = input_->points.data();
    const auto* const indices = indices_->data();
    const std::size_t count = indices_->size();
    std::size_t inliers = 0;
    for (std::size_t i = 0; i < count; ++i) {
      const pcl::PointXYZ& p = points[indices[i]];
      const float distance = (a * p.x + c * p.z) + (b * p.y + d);
      inliers += static_cast<double>(std::abs(distance)) < threshold ? 1 : 0;
    }
    return inliers;
  }
};

}  // namespace lkcalib
