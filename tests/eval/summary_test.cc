#include "lkcalib/eval/summary.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lkcalib {
namespace {

TEST(SummarizeAbsolute, StatisticsOfAbsoluteValues) {
  const SummaryStatistics stats = SummarizeAbsolute({-1.0, 2.0, -3.0, 4.0});
  EXPECT_EQ(stats.count, 4);
  EXPECT_DOUBLE_EQ(stats.mean, 2.5);
  EXPECT_DOUBLE_EQ(stats.min, 1.0);
  EXPECT_DOUBLE_EQ(stats.max, 4.0);
  EXPECT_NEAR(stats.std_dev, std::sqrt(5.0 / 3.0), 1e-15);  // sample std of 1,2,3,4
}

TEST(SummarizeAbsolute, EmptyAndSingle) {
  EXPECT_EQ(SummarizeAbsolute({}).count, 0);
  const SummaryStatistics one = SummarizeAbsolute({-0.5});
  EXPECT_DOUBLE_EQ(one.mean, 0.5);
  EXPECT_DOUBLE_EQ(one.std_dev, 0.0);
}

}  // namespace
}  // namespace lkcalib
