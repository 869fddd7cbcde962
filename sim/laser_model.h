// 2-D laser range finder model, URG-04LX class (docs/sensors.md, "Hokuyo URG-04LX"): 682
// beams of 360/1024 deg, range 0.02-5.6 m, Gaussian range noise measured on a real URG-04LX
// recording (`lkcalib laser-noise`, results/sensors/urg04lx_noise/: 3 mm to 1 m, rising to a
// 4.6 mm plateau; the datasheet's accuracy read as 2 sigma is the overlay
// experiments/sim/overlays/urg04lx_datasheet.yaml), a range bias that grows with the darkness
// of the surface (albedo at the hit), with incidence and with distance — the paper's
// "crenels" on a chessboard — and dropouts that rise with incidence on dark surfaces
// (the paper sees losses from about 30 deg). Optional mixed pixels at depth edges. Error
// returns are invalid, never a range.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/scene.h"

namespace lkcalib::sim {

struct LaserConfig {
  double angle_min = -2.0862;                // rad, SCIP step 44 of 1024 (front = step 384)
  double angle_increment = 0.0061359;        // rad, 2 pi / 1024
  int beams = 682;                           // steps 44..725
  double range_min = 0.02, range_max = 5.6;  // m
  // Range sigma: noise_sigma_near up to noise_near_limit, noise_fraction_far x range beyond,
  // at most noise_sigma_max (0: no cap). Defaults: the real URG-04LX (above).
  double noise_sigma_near = 0.003;     // m
  double noise_near_limit = 1.0;       // m
  double noise_fraction_far = 0.0033;  // of range
  double noise_sigma_max = 0.0046;     // m
  // Bias: bias_black * darkness * (1 + bias_incidence_gain (1/cos(theta) - 1)) *
  // (range / bias_reference_range)^bias_range_exponent, darkness = 1 on the black print and
  // 0 on the white paper. Defaults give a 5.76 cm crenel at 2 m and 30 deg (the paper's
  // Figure 4); the model's form is uncertain (docs/sensors.md).
  double bias_black = 0.0325;
  double bias_incidence_gain = 5.0;
  double bias_reference_range = 2.0;
  double bias_range_exponent = 1.0;
  double albedo_black = 0.05, albedo_white = 0.90;  // what darkness 1 and 0 mean
  // Dropouts: probability dropout_max * darkness * logistic((theta - onset) / width - ln 9),
  // a tenth of dropout_max at the onset, half of it 2.2 widths later.
  double dropout_max = 0.8;
  double dropout_onset_deg = 30.0;
  double dropout_width_deg = 4.0;
  double min_return_cosine = 0.02;  // grazing beyond this: no return
  bool mixed_pixels = false;
  double beam_divergence = 0.01;   // rad, full footprint (< 20 mm at 2 m)
  double mixed_pixel_jump = 0.10;  // m, range spread inside the footprint that mixes
  bool Check(std::string* error) const;
};

struct LaserScan {
  std::vector<double> ranges;           // metres; meaningful where valid
  std::vector<std::uint8_t> valid;      // 0 for error returns
  std::vector<double> intensities;      // albedo * cos(theta) / range^2, arbitrary units
  std::vector<std::uint8_t> on_target;  // the beam's exact ray hit the target
};

double RangeSigma(const LaserConfig& config, double range);
double RangeBias(const LaserConfig& config, double albedo, double incidence, double range);
double DropoutProbability(const LaserConfig& config, double albedo, double incidence);

// One scan from the laser at world_from_laser; `stream` separates scans of one seed.
LaserScan SimulateScan(const Scene& scene, const RigidTransform& world_from_laser,
                       const LaserConfig& config, std::uint64_t seed, std::uint64_t stream);

}  // namespace lkcalib::sim
