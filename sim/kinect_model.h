// Kinect v1 depth camera model (docs/sensors.md, "Kinect v1 depth camera"): a pinhole at
// 640x480 with the OpenNI default intrinsics; depth from disparity z = b f / d with the
// disparity measured in 1/8 px steps, so every valid depth lies on z = b f / (k / 8) for an
// integer k; Gaussian disparity noise, lateral pixel jitter and, as an option, the Nguyen
// et al. axial noise; valid range 0.8-4.0 m, invalid = 0. Rays are cast in 4x4 tiles with
// rtcIntersect16 (coherent), the noise comes from counter-based draws per pixel.
//
// The random error is anchored to measured Kinects (docs/sensors.md; the sensor report
// results/sensors/ checks it): Khoshelham & Oude Elberink (2012) measured sigma_z =
// 1.425e-3 z^2 about a plane. Since z = b f / d, sigma_z = z^2 sigma_d / (b f), i.e. a total
// disparity error sigma_d = 1.425e-3 b f = 0.0615 px at the nominal b f. The 1/8 px rounding
// contributes (1/8) / sqrt(12) = 0.0361 px of it (a plane's disparities fall anywhere between
// two levels), so the Gaussian part is sqrt(0.0615^2 - 0.0361^2) = 0.050 px. The lateral
// jitter is Nguyen, Izadi & Lovell's (2012) lateral noise, sigma_L ~ 0.8 px: it moves depth
// edges (which surface a pixel sees), not the depth of a pixel on a smooth surface, since
// Nguyen et al. found the axial noise independent of incidence up to 60 deg
// (lateral_jitter_mode "edge"). simkinect (Handa et al.) instead shifts the whole ray
// ("ray", experiments/sim/overlays/simkinect.yaml), which adds z tan(theta) sigma / f on a
// tilted plane.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lkcalib/sensor/depth_unit.h"
#include "lkcalib/sensor/pinhole_camera.h"
#include "sim/scene.h"

namespace lkcalib::sim {

// The pinhole part (sensor/pinhole_camera.h) has the ROS/OpenNI defaults; the Kinect's
// depth image is undistorted.
struct DepthCameraConfig : PinholeCamera {
  double baseline = 0.075;                   // m, wiki.ros.org kinect_calibration/technical
  int subpixel_steps = 8;                    // disparity quantum 1/8 px
  double disparity_noise_px = 0.05;          // sigma, from Khoshelham's sigma_z (see above)
  double lateral_jitter_px = 0.8;            // sigma, Nguyen et al.'s lateral noise
  std::string lateral_jitter_mode = "edge";  // "edge": moves edges only; "ray": simkinect
  bool nguyen_axial_noise = false;           // Nguyen, Izadi & Lovell 2012 axial sigma on z
  double min_range = 0.8, max_range = 4.0;   // m, default mode
  int raw_offset = 1090;                     // raw 11-bit value = raw_offset - 8 d (doff, ROS)
  // The unit's own calibration, unknown to the driver, which converts with the nominal
  // fx and baseline above: its true focal length (0 = nominal; real units 571-594 px) and
  // a disparity offset (px; 0.25 px puts 4 m off by ~9 cm, the error of the common raw
  // to metres fit). The output stays on the nominal lattice z = b fx / (k / 8).
  double unit_fx = 0.0, unit_fy = 0.0;
  double unit_disparity_offset_px = 0.0;
  // The unit's fixed-pattern disparity distortion, as Herrera et al. model and correct it
  // (TPAMI 2012, Eq. 5: d_k = d + beta(u, v) exp(alpha0 - alpha1 d), sensor/depth_unit.h): the
  // unit reads the raw d whose correction is the true raw value, d + beta exp(alpha0 - alpha1
  // d) = d_true, solved by Newton's method before the raw value is rounded. `disparity_distortion`
  // names the depth unit file (lkcalib-depth-unit/1 or the toolbox's YAML) whose map and decay
  // it is, relative to the config's folder; the driver, as for unit_fx, does not know it. Off
  // (empty) by default; the portable tiles only (no AVX-512 tile when on).
  std::string disparity_distortion;
  std::shared_ptr<const DisparityDistortion> distortion_map;  // loaded from it
  bool Check(std::string* error) const;
};

// The raw value a unit with `distortion` reads at (u, v) where the undistorted raw value is
// `raw` (continuous): the d with d + beta(u, v) exp(alpha0 - alpha1 d) = raw; `raw` itself
// where beta is unknown.
double DistortedRaw(const DisparityDistortion& distortion, int u, int v, double raw);

struct DepthFrame {
  int width = 0, height = 0;
  std::vector<std::uint16_t> depth_mm;       // 0 = invalid (OpenNI/TUM convention)
  std::vector<std::uint16_t> raw_disparity;  // 11-bit, 2047 = invalid
  std::vector<std::uint8_t> target_mask;     // 255 where the pixel's ray hit the target
};

// Quantised depth for a true depth z and a disparity error (px); 0 when out of range.
double QuantisedDepth(double z, double disparity_error_px, const DepthCameraConfig& config,
                      int* subpixel_disparity);

// Renders one frame; `stream` separates the noise of different frames of one seed.
DepthFrame RenderDepthFrame(const Scene& scene, const RigidTransform& world_from_depth,
                            const DepthCameraConfig& config, std::uint64_t seed,
                            std::uint64_t stream, int threads);
// Which images to produce besides the depth: the raw disparity and the target mask are
// extras of the simulator (the mask is ground truth, not sensor output).
struct DepthOutputs {
  bool raw_disparity = true;
  bool target_mask = true;
  // Only the 4x4 tiles that meet this box [u_min, v_min, u_max, v_max] (inclusive) are
  // rendered; the other pixels are invalid (0 mm, raw 2047, off the target). A pixel's
  // value does not depend on the box (its noise is drawn from its own index): what a
  // sweep's in-memory extraction reads of the user's ROI is what the full frame holds.
  std::optional<std::array<int, 4>> region;
};

// The same into an existing frame, reusing its buffers (no allocation when the size
// holds); the images not asked for are left empty.
void RenderDepthFrame(const Scene& scene, const RigidTransform& world_from_depth,
                      const DepthCameraConfig& config, std::uint64_t seed, std::uint64_t stream,
                      int threads, DepthFrame* frame, const DepthOutputs& outputs = DepthOutputs());

// The frame's rays cast bare (the benchmarks' yardstick): sim/depth_rays.h.

}  // namespace lkcalib::sim
