// The depth unit (sensor/depth_unit.h): Herrera et al.'s disparity model against the forms it
// generalises (a stream's raw_offset, rt-depth's correction), and the map's Eq. (5).
#include "lkcalib/sensor/depth_unit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lkcalib/geometry/depth_correction.h"

namespace lkcalib {
namespace {

DepthIntrinsics Nominal() {
  DepthIntrinsics k;  // 575.8157, (314.5, 235.5), b = 0.075
  k.raw_offset = 1090;
  return k;
}

TEST(DepthUnit, OfARawOffsetIsTheOldConversion) {
  const DepthIntrinsics k = Nominal();
  const DepthUnit unit = DepthUnitOf(k);
  for (int raw : {400, 700, 900, 1000, 1080}) {
    const double expected = 8 * k.fx * k.baseline / (k.raw_offset - raw);
    EXPECT_NEAR(unit.Depth(10, 20, static_cast<std::uint16_t>(raw)), expected, 1e-12 * expected);
    EXPECT_NEAR(unit.RawOf(expected), raw, 1e-9);
  }
  EXPECT_EQ(unit.Depth(0, 0, 2047), 0.0);
  EXPECT_EQ(unit.Depth(0, 0, 1095), 0.0);  // beyond infinity: no depth
  const DepthIntrinsics back = unit.Intrinsics(0.001);
  EXPECT_NEAR(back.baseline, k.baseline, 1e-15);
  EXPECT_NEAR(back.raw_offset, k.raw_offset, 1e-9);
  EXPECT_EQ(back.fx, k.fx);
}

TEST(DepthUnit, CorrectedUnitIsRtDepthsCorrection) {
  const DepthIntrinsics k = Nominal();
  const DepthUnit nominal = DepthUnitOf(k);
  const double scale = 1.021, offset = -0.37, bf = k.baseline * k.fx;
  const DepthUnit corrected = CorrectedUnit(nominal, scale, offset, bf);
  const DepthCorrection correction{scale, offset};
  for (int raw : {500, 800, 1000}) {
    for (const auto& [u, v] : {std::array<int, 2>{3, 7}, std::array<int, 2>{600, 400}}) {
      const double z_m = nominal.Depth(u, v, static_cast<std::uint16_t>(raw));
      const Eigen::Vector3d measured(z_m * (u - k.cx) / k.fx, z_m * (v - k.cy) / k.fy, z_m);
      Eigen::Vector3d expected;
      ASSERT_TRUE(CorrectPoint(measured, correction, bf, &expected));
      const double z = corrected.Depth(u, v, static_cast<std::uint16_t>(raw));
      const Eigen::Vector3d point(z * (u - corrected.camera.cx) / corrected.camera.fx,
                                  z * (v - corrected.camera.cy) / corrected.camera.fy, z);
      EXPECT_LT((point - expected).norm(), 1e-12) << raw << " at " << u << ", " << v;
    }
  }
}

TEST(DepthUnit, MapCorrectsTheDisparityAsTheToolboxDoes) {
  DepthUnit unit = DepthUnitOf(Nominal());
  unit.camera.width = 3;
  unit.camera.height = 2;
  DisparityDistortion map;
  map.width = 3;
  map.height = 2;
  map.beta = {1.5f, -2.0f, NAN, 0.0f, 4.0f, -0.5f};
  map.alpha0 = 2.633635;
  map.alpha1 = 0.003853;
  unit.distortion = map;
  std::string error;
  ASSERT_TRUE(unit.Check(&error)) << error;
  DepthImage raw;
  raw.width = 3;
  raw.height = 2;
  raw.values = {800, 800, 800, 800, 900, 2047};
  const DepthImage with = unit.DepthFromRaw(raw, 0.0001);
  const DepthImage without = unit.DepthFromRaw(raw, 0.0001, false);
  for (int i = 0; i < 5; ++i) {
    const int u = i % 3, v = i / 3;
    const double d = raw.values[i];
    const double beta = std::isfinite(map.beta[i]) ? map.beta[i] : 0.0;
    const double d_k = d + beta * std::exp(map.alpha0 - map.alpha1 * d);
    const double z = 1.0 / (unit.c1 * d_k + unit.c0);
    EXPECT_EQ(with.values[i], static_cast<std::uint16_t>(std::round(z / 0.0001))) << i;
    EXPECT_NEAR(unit.Depth(u, v, raw.values[i]), z, 1e-12);
    EXPECT_EQ(without.values[i],
              static_cast<std::uint16_t>(std::round(1.0 / (unit.c1 * d + unit.c0) / 0.0001)));
  }
  EXPECT_EQ(with.values[5], 0);
  EXPECT_EQ(map.KnownPixels(), 5);
  // The map must be the image's size.
  unit.distortion->width = 2;
  EXPECT_FALSE(unit.Check(&error));
  EXPECT_NE(error.find("image's size"), std::string::npos) << error;
}

TEST(DepthUnit, CheckRefusesAnIncreasingDepth) {
  DepthUnit unit = DepthUnitOf(Nominal());
  unit.c1 = -unit.c1;
  std::string error;
  EXPECT_FALSE(unit.Check(&error));
  EXPECT_NE(error.find("c1 < 0"), std::string::npos) << error;
}

}  // namespace
}  // namespace lkcalib
