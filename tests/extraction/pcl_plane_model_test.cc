// PclPlaneModel's inlier count (extraction/pcl_plane_model.h) against PCL's own
// SampleConsensusModelPlane::countWithinDistance: equal for every model and threshold, on
// clouds of a board, a floor and clutter, with PCL's RANSAC hypotheses (three points each)
// and with models that are not unit-normal, on every point or on an index subset.
#include "lkcalib/extraction/pcl_plane_model.h"

#include <gtest/gtest.h>

#include <random>

namespace lkcalib {
namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr Clutter(std::mt19937* random) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  std::normal_distribution<float> noise(0.0f, 0.006f);
  std::uniform_real_distribution<float> spread(-1.0f, 1.0f);
  for (int i = 0; i < 6000; ++i) {
    const float s = spread(*random), t = spread(*random);
    switch (i % 3) {
      case 0:  // a board 2 m ahead, turned
        cloud->push_back(pcl::PointXYZ(0.4f * s, 0.3f * t, 2.0f + 0.2f * s + noise(*random)));
        break;
      case 1:  // the floor
        cloud->push_back(pcl::PointXYZ(1.5f * s, 0.8f + noise(*random), 2.5f + t));
        break;
      default:  // clutter
        cloud->push_back(pcl::PointXYZ(s, t, 3.0f + spread(*random)));
    }
  }
  return cloud;
}

TEST(PclPlaneModel, CountsAsPclsOwnCount) {
  std::mt19937 random(20261217);
  const pcl::PointCloud<pcl::PointXYZ>::Ptr cloud = Clutter(&random);
  PclPlaneModel model(cloud, /*random=*/false);
  const auto pcl_count = [&model](const Eigen::VectorXf& c, double threshold) {
    return model.pcl::SampleConsensusModelPlane<pcl::PointXYZ>::countWithinDistance(c, threshold);
  };
  std::uniform_int_distribution<int> pick(0, static_cast<int>(cloud->size()) - 1);
  std::uniform_real_distribution<float> coefficient(-2.0f, 2.0f);
  int models = 0, nonzero = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Eigen::VectorXf c(4);
    if (trial % 2 == 0) {  // a RANSAC hypothesis through three points, as PCL makes it
      const pcl::Indices sample = {pick(random), pick(random), pick(random)};
      if (!model.computeModelCoefficients(sample, c)) continue;
    } else {  // any four numbers: the count does not assume a unit normal
      for (int k = 0; k < 4; ++k) c[k] = coefficient(random);
    }
    for (const double threshold : {0.001, 0.005, 0.02, 0.07, 0.3}) {
      const std::size_t ours = model.countWithinDistance(c, threshold);
      ASSERT_EQ(ours, pcl_count(c, threshold)) << "trial " << trial << ", threshold " << threshold;
      nonzero += ours > 0;
    }
    ++models;
  }
  EXPECT_GT(models, 1900);
  EXPECT_GT(nonzero, 5000);
  // An invalid model (not four coefficients) counts nothing, as PCL's.
  EXPECT_EQ(model.countWithinDistance(Eigen::VectorXf::Zero(3), 0.02), 0u);
}

TEST(PclPlaneModel, CountsOnlyTheIndicesItWasGiven) {
  std::mt19937 random(7);
  const pcl::PointCloud<pcl::PointXYZ>::Ptr cloud = Clutter(&random);
  pcl::Indices some;
  for (int i = 0; i < static_cast<int>(cloud->size()); i += 7) some.push_back(i);
  PclPlaneModel model(cloud, some, /*random=*/false);
  Eigen::VectorXf c(4);
  c << 0.0f, 1.0f, 0.0f, -0.8f;  // the floor
  const std::size_t ours = model.countWithinDistance(c, 0.02);
  EXPECT_EQ(ours,
            model.pcl::SampleConsensusModelPlane<pcl::PointXYZ>::countWithinDistance(c, 0.02));
  EXPECT_GT(ours, 200u);
  EXPECT_LT(ours, some.size());
}

}  // namespace
}  // namespace lkcalib
