// The laser noise measurement (sensor/laser_noise.h) on scans made here with a known
// random error: the second differences give sigma back through a drift and a sway that a
// standard deviation would count; the dropouts, the beams beside an edge, the flickering
// beams and the static span found from the scan-to-scan change.
#include "lkcalib/sensor/laser_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "testing/errors.h"

namespace lkcalib {
namespace {

constexpr int kBeams = 400;

// Beam b sees a wall at 0.6 + 2.2 b / kBeams m (so every interval of 0.5-3 m has beams)
// with Gaussian noise of `sigma` m, a sway of `sway` m at 0.5 Hz and a drift of 1 mm/s;
// scans at 10 Hz. After `moving_from` scans the sensor moves away at 0.2 m/s.
LaserScanSeries Recording(double sigma, double sway, int scans, int moving_from = 1 << 30) {
  std::mt19937_64 random(7);
  std::normal_distribution<double> noise(0.0, sigma);
  LaserScanSeries series;
  for (int s = 0; s < scans; ++s) {
    const double t = 0.1 * s;
    series.times.push_back(t);
    LaserScanRecord scan;
    const double motion = 0.001 * t + sway * std::sin(M_PI * t) +
                          (s >= moving_from ? 0.2 * 0.1 * (s - moving_from) : 0.0);
    for (int b = 0; b < kBeams; ++b) {
      scan.angles.push_back(-1.0 + 0.005 * b);
      scan.ranges.emplace_back(0.6 + 2.2 * b / kBeams + motion + noise(random));
      scan.intensities.emplace_back();
    }
    series.scans.push_back(scan);
  }
  return series;
}

TEST(LaserNoise, SecondDifferencesGiveSigmaThroughDriftAndSway) {
  LaserNoiseOptions options;
  options.last_scan = 39;
  const LaserScanSeries series = Recording(0.004, 0.01, 40);
  const LaserNoise noise = MeasureLaserNoise(series, options, "rec");
  ASSERT_EQ(noise.ranges.size(), options.range_edges.size() - 1);
  for (size_t k = 0; k < 4; ++k) {  // 0.5-3 m
    SCOPED_TRACE(k);
    EXPECT_GT(noise.ranges[k].beams, 20);
    EXPECT_NEAR(noise.ranges[k].sigma, 0.004, 0.0004);
    EXPECT_EQ(noise.ranges[k].dropout, 0.0);
  }
  // The standard deviation of a beam over the span would have counted the sway: ~7 mm.
  double mean = 0, variance = 0;
  for (int s = 0; s < 40; ++s) mean += *series.scans[s].ranges[100] / 40;
  for (int s = 0; s < 40; ++s) variance += std::pow(*series.scans[s].ranges[100] - mean, 2) / 39;
  EXPECT_GT(std::sqrt(variance), 0.0065);
}

TEST(LaserNoise, DropoutsEdgesAndFlickeringBeamsAreKeptApart) {
  LaserScanSeries series = Recording(0.003, 0.0, 30);
  for (int s = 0; s < 30; ++s) {
    if (s % 4 == 0) series.scans[s].ranges[50].reset();                // a quarter lost
    series.scans[s].ranges[200] = *series.scans[s].ranges[200] + 0.5;  // an edge: 199 and 201
    if (s % 2) series.scans[s].ranges[300] = *series.scans[s].ranges[300] + 0.02;  // flicker
  }
  LaserNoiseOptions options;
  options.last_scan = 29;
  const LaserNoise noise = MeasureLaserNoise(series, options, "rec");
  EXPECT_NEAR(noise.beams[50].dropout, 8.0 / 30.0, 1e-12);
  EXPECT_FALSE(noise.beams[199].used);
  EXPECT_FALSE(noise.beams[201].used);
  EXPECT_TRUE(noise.beams[198].used);
  int outliers = 0;
  for (const RangeNoise& r : noise.ranges) outliers += r.outliers;
  EXPECT_EQ(outliers, 1);  // beam 300, 20 mm flicker: sigma ~ 8 mm against 3 mm
  for (size_t k = 0; k < 4; ++k) EXPECT_NEAR(noise.ranges[k].sigma, 0.003, 0.0003) << k;
}

TEST(LaserNoise, TheStaticSpanEndsWhereTheSensorStartsMoving) {
  const LaserScanSeries series = Recording(0.004, 0.0, 80, 45);
  const LaserNoise noise = MeasureLaserNoise(series, LaserNoiseOptions(), "rec");
  EXPECT_TRUE(noise.span_found);
  EXPECT_EQ(noise.first_scan, 0);
  EXPECT_EQ(noise.last_scan, 45);  // scan 46 is the first one moved
  EXPECT_NEAR(noise.ranges[1].sigma, 0.004, 0.0004);
  LaserNoiseOptions bad;
  bad.first_scan = 80;
  EXPECT_EQ(testing::InputErrorOf([&] { MeasureLaserNoise(series, bad, "rec.csv"); }),
            "rec.csv: --scans: the first scan 80 is not one of the 80 scans");
  bad.first_scan = 10;
  bad.last_scan = 11;
  EXPECT_NE(testing::InputErrorOf([&] {
              MeasureLaserNoise(series, bad, "rec.csv");
            }).find("at least 3 scans, got 2"),
            std::string::npos);
}

}  // namespace
}  // namespace lkcalib
