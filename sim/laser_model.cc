#include "sim/laser_model.h"

#include <algorithm>
#include <cmath>

#include "sim/counter_random.h"

namespace lkcalib::sim {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

double Darkness(const LaserConfig& config, double albedo) {
  return std::clamp((config.albedo_white - albedo) / (config.albedo_white - config.albedo_black),
                    0.0, 1.0);
}

}  // namespace

bool LaserConfig::Check(std::string* error) const {
  if (beams <= 0 || beams > 100000 || !(angle_increment > 0)) {
    *error = "laser: expected 1..100000 beams and angle_increment > 0";
    return false;
  }
  if (!(range_min >= 0 && range_max > range_min)) {
    *error = "laser.range_min/range_max: expected 0 <= min < max";
    return false;
  }
  if (!(noise_sigma_near >= 0 && noise_fraction_far >= 0 && noise_near_limit > 0 &&
        noise_sigma_max >= 0)) {
    *error = "laser: expected non-negative noise (and noise_sigma_max) and noise_near_limit > 0";
    return false;
  }
  if (!(bias_reference_range > 0 && albedo_white > albedo_black && dropout_max >= 0 &&
        dropout_max <= 1 && dropout_width_deg > 0 && beam_divergence >= 0)) {
    *error =
        "laser: expected bias_reference_range > 0, albedo_white > albedo_black, "
        "dropout_max in [0, 1], dropout_width_deg > 0";
    return false;
  }
  return true;
}

double RangeSigma(const LaserConfig& config, double range) {
  const double sigma = range <= config.noise_near_limit ? config.noise_sigma_near
                                                        : config.noise_fraction_far * range;
  return config.noise_sigma_max > 0 ? std::min(sigma, config.noise_sigma_max) : sigma;
}

double RangeBias(const LaserConfig& config, double albedo, double incidence, double range) {
  const double incidence_factor =
      1.0 + config.bias_incidence_gain * (1.0 / std::cos(incidence) - 1.0);
  const double range_factor =
      std::pow(range / config.bias_reference_range, config.bias_range_exponent);
  return config.bias_black * Darkness(config, albedo) * incidence_factor * range_factor;
}

double DropoutProbability(const LaserConfig& config, double albedo, double incidence) {
  // Shifted by ln 9 so that at the onset the rate is a tenth of its maximum: the onset is
  // where returns start to drop out (the paper's "from about 30 deg"), not the midpoint.
  const double x =
      (incidence / kDegree - config.dropout_onset_deg) / config.dropout_width_deg - std::log(9.0);
  return config.dropout_max * Darkness(config, albedo) / (1.0 + std::exp(-x));
}

LaserScan SimulateScan(const Scene& scene, const RigidTransform& world_from_laser,
                       const LaserConfig& config, std::uint64_t seed, std::uint64_t stream) {
  LaserScan scan;
  scan.ranges.assign(config.beams, 0.0);
  scan.valid.assign(config.beams, 0);
  scan.intensities.assign(config.beams, 0.0);
  scan.on_target.assign(config.beams, 0);
  const FastGaussian& gaussian = FastGaussian::Instance();
  const Eigen::Vector3d origin = world_from_laser.translation;
  for (int beam = 0; beam < config.beams; ++beam) {
    const double angle = config.angle_min + beam * config.angle_increment;
    const Eigen::Vector3d direction =
        world_from_laser.rotation * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
    const Hit hit = scene.Intersect(origin, direction, 0.0, 1e3);
    if (!hit.valid) continue;
    scan.on_target[beam] = hit.on_target ? 1 : 0;
    const double cos_incidence = std::abs(hit.normal.dot(direction));
    if (cos_incidence < config.min_return_cosine) continue;
    const double incidence = std::acos(std::min(1.0, cos_incidence));
    const std::uint64_t bits = CounterHash(seed, stream, static_cast<std::uint64_t>(beam));
    const std::uint64_t more = Mix64(bits);
    if (ToUniform(more) < DropoutProbability(config, hit.albedo, incidence)) continue;

    double range = hit.distance;
    if (config.mixed_pixels && config.beam_divergence > 0) {
      // The footprint's two edges: a footprint across a depth jump returns a blend.
      const double half = 0.5 * config.beam_divergence;
      double spread_min = range, spread_max = range, sum = range;
      for (double offset : {-half, half}) {
        const Eigen::Vector3d edge =
            world_from_laser.rotation *
            Eigen::Vector3d(std::cos(angle + offset), std::sin(angle + offset), 0.0);
        const Hit edge_hit = scene.Intersect(origin, edge, 0.0, 1e3);
        const double edge_range = edge_hit.valid ? edge_hit.distance : range;
        spread_min = std::min(spread_min, edge_range);
        spread_max = std::max(spread_max, edge_range);
        sum += edge_range;
      }
      if (spread_max - spread_min > config.mixed_pixel_jump) range = sum / 3.0;
    }
    range += RangeBias(config, hit.albedo, incidence, hit.distance);
    range += RangeSigma(config, range) * gaussian(static_cast<std::uint32_t>(bits));
    if (range < config.range_min || range > config.range_max) continue;
    scan.ranges[beam] = range;
    scan.valid[beam] = 1;
    scan.intensities[beam] = hit.albedo * cos_incidence / (hit.distance * hit.distance);
  }
  return scan;
}

}  // namespace lkcalib::sim
