#include "lkcalib/eval/kruskal_wallis.h"

#include <gtest/gtest.h>

#include "lkcalib/common/error.h"

namespace lkcalib {
namespace {

// Test vectors from docs/sensors.md (scipy.stats.kruskal and R kruskal.test agree).
TEST(KruskalWallis, NoTies) {
  const KruskalWallisResult r = KruskalWallis({{1, 3, 5, 7, 9}, {2, 4, 6, 8, 10}});
  EXPECT_NEAR(r.h, 0.2727272727, 1e-9);
  EXPECT_NEAR(r.p, 0.6015081344, 1e-9);
  EXPECT_EQ(r.degrees_of_freedom, 1);
}

TEST(KruskalWallis, ThreeGroupsWithTies) {
  const KruskalWallisResult r =
      KruskalWallis({{6.3, 5.4, 5.7, 5.2, 5.0}, {6.9, 7.0, 6.1, 7.9}, {7.2, 6.9, 6.1, 6.5}});
  EXPECT_NEAR(r.h, 7.113812154696133, 1e-9);
  EXPECT_NEAR(r.p, 0.028526948491942164, 1e-9);
}

TEST(KruskalWallis, HeavyTies) {
  const KruskalWallisResult r = KruskalWallis({{1, 1, 1}, {2, 2, 2}, {2, 2}});
  EXPECT_NEAR(r.h, 7.0, 1e-9);
  EXPECT_NEAR(r.p, 0.0301973834, 1e-9);
}

TEST(KruskalWallis, AllEqualIsNoEvidence) {
  const KruskalWallisResult r = KruskalWallis({{3, 3}, {3, 3, 3}});
  EXPECT_EQ(r.h, 0.0);
  EXPECT_EQ(r.p, 1.0);
}

TEST(KruskalWallis, RefusesEmptyOrSingleGroup) {
  EXPECT_THROW(KruskalWallis({{1, 2}}), InputError);
  EXPECT_THROW(KruskalWallis({{1, 2}, {}}), InputError);
}

}  // namespace
}  // namespace lkcalib
