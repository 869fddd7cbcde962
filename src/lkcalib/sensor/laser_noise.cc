#include "lkcalib/sensor/laser_noise.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/common/format.h"
#include "lkcalib/common/median.h"

namespace lkcalib {
namespace {

// The median over beams valid in both scans of |a - b|; 0 when none is.
double Motion(const LaserScanRecord& a, const LaserScanRecord& b) {
  std::vector<double> changes;
  for (size_t i = 0; i < a.ranges.size() && i < b.ranges.size(); ++i) {
    if (a.ranges[i] && b.ranges[i]) changes.push_back(std::abs(*a.ranges[i] - *b.ranges[i]));
  }
  return changes.empty() ? 0.0 : Median(changes);
}

}  // namespace

LaserNoise MeasureLaserNoise(const LaserScanSeries& series, const LaserNoiseOptions& options,
                             const std::string& source) {
  const int count = static_cast<int>(series.scans.size());
  LaserNoise noise;
  noise.motion.assign(series.scans.size(), 0.0);
  for (int s = 1; s < count; ++s) noise.motion[s] = Motion(series.scans[s], series.scans[s - 1]);
  noise.first_scan = options.first_scan;
  if (options.first_scan < 0 || options.first_scan >= count)
    throw InputError(source + ": --scans: the first scan " + std::to_string(options.first_scan) +
                     " is not one of the " + std::to_string(count) + " scans");
  if (options.last_scan >= 0) {
    noise.last_scan = std::min(options.last_scan, count - 1);
  } else {
    noise.span_found = true;
    noise.last_scan = count - 1;
    std::vector<double> before;
    for (int s = options.first_scan + 1; s < count; ++s) {
      if (static_cast<int>(before.size()) >= options.settle &&
          noise.motion[s] > options.motion_factor * Median(before)) {
        noise.last_scan = s - 1;
        break;
      }
      before.push_back(noise.motion[s]);
    }
  }
  const int span = noise.last_scan - noise.first_scan + 1;
  if (span < 3)
    throw InputError(source + ": --scans: expected a static span of at least 3 scans, got " +
                     std::to_string(span));

  const size_t beams = series.scans[noise.first_scan].ranges.size();
  for (size_t b = 0; b < beams; ++b) {
    BeamNoise beam;
    beam.beam = static_cast<int>(b);
    beam.angle = series.scans[noise.first_scan].angles.at(b);
    std::vector<double> values;
    double sum_squares = 0.0;
    for (int s = noise.first_scan; s <= noise.last_scan; ++s) {
      const std::optional<double>& r = series.scans[s].ranges.at(b);
      if (r) values.push_back(*r);
      if (s + 1 > noise.last_scan || s - 1 < noise.first_scan) continue;
      const std::optional<double>& before = series.scans[s - 1].ranges.at(b);
      const std::optional<double>& after = series.scans[s + 1].ranges.at(b);
      if (!r || !before || !after) continue;
      const double d = *after - 2.0 * *r + *before;
      sum_squares += d * d;
      ++beam.differences;
    }
    beam.valid = static_cast<int>(values.size());
    beam.dropout = 1.0 - static_cast<double>(values.size()) / span;
    if (!values.empty()) beam.median = Median(values);
    if (beam.differences > 0) beam.sigma = std::sqrt(sum_squares / (6.0 * beam.differences));
    beam.used = beam.differences >= std::max(2, options.min_valid);
    noise.beams.push_back(beam);
  }
  // Beams beside a range jump see an edge: left out.
  for (size_t b = 0; b < beams; ++b) {
    for (const int d : {-1, 1}) {
      const long n = static_cast<long>(b) + d;
      if (n < 0 || n >= static_cast<long>(beams)) continue;
      const BeamNoise& other = noise.beams[n];
      if (other.valid == 0 || std::abs(other.median - noise.beams[b].median) > options.jump)
        noise.beams[b].used = false;
    }
  }
  for (size_t k = 0; k + 1 < options.range_edges.size(); ++k) {
    RangeNoise bin;
    bin.from = options.range_edges[k];
    bin.to = options.range_edges[k + 1];
    std::vector<const BeamNoise*> inside;
    std::vector<double> sigmas;
    for (const BeamNoise& beam : noise.beams) {
      if (!beam.used || beam.median < bin.from || beam.median >= bin.to) continue;
      inside.push_back(&beam);
      sigmas.push_back(beam.sigma);
    }
    if (!sigmas.empty()) bin.sigma_median = Median(sigmas);
    double variance = 0, dropout = 0;
    for (const BeamNoise* beam : inside) {
      if (beam->sigma > options.outlier_factor * bin.sigma_median) {
        ++bin.outliers;
        continue;
      }
      ++bin.beams;
      variance += beam->sigma * beam->sigma;
      dropout += beam->dropout;
    }
    if (bin.beams > 0) {
      bin.sigma = std::sqrt(variance / bin.beams);
      bin.dropout = dropout / bin.beams;
    }
    noise.ranges.push_back(bin);
  }
  return noise;
}

std::string FormatBeamNoiseCsv(const LaserNoise& noise) {
  std::ostringstream out;
  out << "beam,angle,valid,median_m,sigma_m,dropout,used\n";
  for (const BeamNoise& b : noise.beams) {
    out << b.beam << "," << Fixed(b.angle, 6) << "," << b.valid << "," << Fixed(b.median, 4) << ","
        << Fixed(b.sigma, 6) << "," << Fixed(b.dropout, 4) << "," << (b.used ? 1 : 0) << "\n";
  }
  return out.str();
}

std::string FormatRangeNoiseCsv(const LaserNoise& noise) {
  std::ostringstream out;
  out << "from_m,to_m,beams,outliers,sigma_m,sigma_median_m,dropout\n";
  for (const RangeNoise& r : noise.ranges) {
    out << Fixed(r.from, 2) << "," << Fixed(r.to, 2) << "," << r.beams << "," << r.outliers << ","
        << Fixed(r.sigma, 6) << "," << Fixed(r.sigma_median, 6) << "," << Fixed(r.dropout, 4)
        << "\n";
  }
  return out.str();
}

std::string FormatMotionCsv(const LaserNoise& noise, const LaserScanSeries& series) {
  std::ostringstream out;
  out << "scan,time_s,motion_m,in_span\n";
  for (size_t s = 0; s < noise.motion.size(); ++s) {
    const int i = static_cast<int>(s);
    out << s << "," << Fixed(series.times[s], 6) << "," << Fixed(noise.motion[s], 6) << ","
        << (i >= noise.first_scan && i <= noise.last_scan ? 1 : 0) << "\n";
  }
  return out.str();
}

}  // namespace lkcalib
