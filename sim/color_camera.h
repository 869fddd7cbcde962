// The simulator's colour camera: a grey image of the scene as a camera of the one camera
// model (sensor/pinhole_camera.h: pinhole with Brown-Conrady or equidistant distortion)
// sees it, at its own pose in the rig (camera_from_depth). Each pixel integrates
// `samples` x `samples` rays through its area (the distorted pixel unprojected, so the
// lens's distortion is in the image exactly), each ray's radiance the hit surface's albedo
// lit by a light at the camera (ambient + (1 - ambient) |cos incidence|); then a Gaussian
// blur of `blur_sigma_px` (optics and demosaicing) and Gaussian sensor noise of
// `noise_sigma` grey levels (counter-based, sim/counter_random.h: the same image on any
// thread count), quantised to 8 bits. Missing everything: the ambient sky, mid grey.
#pragma once

#include <cstdint>
#include <string>

#include "lkcalib/geometry/rigid_transform.h"
#include "lkcalib/sensor/color_image.h"
#include "lkcalib/sensor/pinhole_camera.h"
#include "sim/scene.h"

namespace lkcalib::sim {

struct ColorCameraConfig {
  bool enabled = false;  // the config has a color_camera block that renders
  PinholeCamera camera;  // width, height, fx, fy, cx, cy, distortion
  RigidTransform camera_from_depth;
  int samples = 2;             // rays a pixel along each axis
  double ambient = 0.35;       // share of the light that does not depend on incidence
  double blur_sigma_px = 0.5;  // 0: no blur
  double noise_sigma = 2.0;    // grey levels (of 255)
  double exposure = 255.0;     // grey level of a white (albedo 1) surface facing the camera
  bool Check(std::string* error) const;
};

ColorImage RenderColorImage(const Scene& scene, const RigidTransform& world_from_camera,
                            const ColorCameraConfig& config, std::uint64_t seed,
                            std::uint64_t stream, int threads);

}  // namespace lkcalib::sim
