// A laser's random range error from a static recording (`lkcalib laser-noise`): per beam
// the median, the random error and the dropout rate over the scans of a static span; then
// per range interval the pooled sigma, sqrt(mean of the beams' variances), over the beams
// whose range is in it.
//
// A beam's sigma comes from the second differences of its consecutive ranges,
// sigma^2 = mean((r_(s+1) - 2 r_s + r_(s-1))^2) / 6 (exact for independent errors of one
// variance): a motion of the sensor or the scene that is linear over three scans (a robot
// swaying by a centimetre in a second, a warming sensor's drift) cancels, where the
// standard deviation about the median would count it as noise. On the shared URG-04LX
// recording it gives the same sigma over the first 12, 20 or 31 scans (within 10 %), while
// the robot moves by up to 2.6 cm in them. An interval pools the beams whose sigma is within
// `outlier_factor` times its median beam sigma (a beam that flickers between two surfaces
// is not random error; such beams are counted, not pooled).
//
// The static span is given (first and last scan) or found: the motion of scan s is the
// median over beams of |r_s - r_(s-1)|, about 0.95 sigma for a still sensor (the median of
// |N(0, 2 sigma^2)|); the span ends before the first scan, after `settle` scans, whose motion
// exceeds `motion_factor` times the median motion of the scans before it. Beams beside a range
// jump (their median more than `jump` from a neighbour's: an edge, where a beam sees both
// sides) and beams with fewer than `min_valid` second differences are left out of the
// intervals.
#pragma once

#include <string>
#include <vector>

#include "lkcalib/sensor/laser_scan.h"

namespace lkcalib {

struct LaserNoiseOptions {
  int first_scan = 0;
  int last_scan = -1;          // inclusive; -1: found from the motion (above)
  int settle = 5;              // scans always in a found span
  double motion_factor = 2.0;  // a found span ends where motion exceeds this x its median
  double jump = 0.03;          // m
  int min_valid = 5;           // second differences a beam needs
  double outlier_factor = 3.0;
  // Edges of the range intervals (m): [edges[k], edges[k+1]).
  std::vector<double> range_edges = {0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.6};
};

struct BeamNoise {
  int beam = 0;
  double angle = 0.0;    // rad
  int valid = 0;         // valid ranges over the span's scans
  double median = 0.0;   // m (0 when no valid range)
  int differences = 0;   // second differences used (three consecutive valid scans each)
  double sigma = 0.0;    // m, from them (0 when there is none)
  double dropout = 0.0;  // fraction of the span's scans without a valid range
  bool used = false;     // in the intervals: enough differences, no range jump beside it
};

struct RangeNoise {
  double from = 0.0, to = 0.0;  // m
  int beams = 0;                // pooled
  int outliers = 0;             // in the interval, sigma above outlier_factor x the median
  double sigma = 0.0;           // m, pooled: sqrt(mean variance)
  double sigma_median = 0.0;    // m, the median of the beams' sigmas
  double dropout = 0.0;         // mean over the beams
};

struct LaserNoise {
  int first_scan = 0, last_scan = 0;  // the span used, inclusive
  bool span_found = false;            // found from the motion, not given
  std::vector<double> motion;         // per scan (0 for the first), m
  std::vector<BeamNoise> beams;
  std::vector<RangeNoise> ranges;
};

// InputError (naming `source`) when the span holds fewer than 3 scans or lies outside them.
LaserNoise MeasureLaserNoise(const LaserScanSeries& series, const LaserNoiseOptions& options,
                             const std::string& source);

// beam,angle,valid,median_m,sigma_m,dropout,used
std::string FormatBeamNoiseCsv(const LaserNoise& noise);
// from_m,to_m,beams,outliers,sigma_m,sigma_median_m,dropout
std::string FormatRangeNoiseCsv(const LaserNoise& noise);
// scan,time_s,motion_m,in_span
std::string FormatMotionCsv(const LaserNoise& noise, const LaserScanSeries& series);

}  // namespace lkcalib
