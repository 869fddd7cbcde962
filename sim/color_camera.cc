#include "sim/color_camera.h"

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

#include "sim/counter_random.h"

namespace lkcalib::sim {

bool ColorCameraConfig::Check(std::string* error) const {
  if (!camera.Check(error)) {
    *error = "color_camera: " + *error;
    return false;
  }
  if (samples < 1 || samples > 8 || !(ambient >= 0 && ambient <= 1) ||
      !(blur_sigma_px >= 0 && blur_sigma_px <= 5) || !(noise_sigma >= 0 && noise_sigma <= 50) ||
      !(exposure > 0 && exposure <= 1000)) {
    *error =
        "color_camera: expected samples 1..8, ambient 0..1, blur_sigma_px 0..5, noise_sigma 0..50, "
        "exposure in (0, 1000]";
    return false;
  }
  return true;
}

namespace {

size_t Index(int i) { return static_cast<size_t>(i); }

// Separable Gaussian blur, the kernel cut at 3 sigma, edges clamped.
void Blur(std::vector<float>* image, int width, int height, double sigma) {
  if (!(sigma > 0)) return;
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  std::vector<float> kernel(static_cast<size_t>(2 * radius + 1));
  float total = 0;
  for (int k = -radius; k <= radius; ++k)
    total += kernel[Index(k + radius)] =
        static_cast<float>(std::exp(-0.5 * k * k / (sigma * sigma)));
  for (float& k : kernel) k /= total;
  std::vector<float> pass(image->size());
  const auto at = [width](int v, int u) {
    return static_cast<size_t>(v) * static_cast<size_t>(width) + static_cast<size_t>(u);
  };
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      float sum = 0;
      for (int k = -radius; k <= radius; ++k)
        sum += kernel[Index(k + radius)] * (*image)[at(v, std::clamp(u + k, 0, width - 1))];
      pass[at(v, u)] = sum;
    }
  }
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      float sum = 0;
      for (int k = -radius; k <= radius; ++k)
        sum += kernel[Index(k + radius)] * pass[at(std::clamp(v + k, 0, height - 1), u)];
      (*image)[at(v, u)] = sum;
    }
  }
}

}  // namespace

ColorImage RenderColorImage(const Scene& scene, const RigidTransform& world_from_camera,
                            const ColorCameraConfig& config, std::uint64_t seed,
                            std::uint64_t stream, int threads) {
  const PinholeCamera& camera = config.camera;
  const int width = camera.width, height = camera.height, n = config.samples;
  std::vector<float> radiance(static_cast<size_t>(width) * static_cast<size_t>(height), 0.0f);
  const Eigen::Vector3d origin = world_from_camera.translation;
  const auto render_rows = [&](int first_row, int step) {
    for (int v = first_row; v < height; v += step) {
      for (int u = 0; u < width; ++u) {
        double sum = 0.0;
        for (int s = 0; s < n * n; ++s) {
          const int column = s % n, row = s / n;  // of the pixel's n x n samples
          const Eigen::Vector2d pixel(u - 0.5 + (column + 0.5) / n, v - 0.5 + (row + 0.5) / n);
          const std::optional<Eigen::Vector3d> ray = camera.Unproject(pixel);
          double value = 0.5 * config.ambient;  // beyond the scene
          if (ray) {
            const Eigen::Vector3d direction = (world_from_camera.rotation * *ray).normalized();
            const Hit hit = scene.Intersect(origin, direction, 1e-3, 1e3);
            if (hit.valid) {
              const double cosine = std::abs(hit.normal.dot(direction));
              value = hit.albedo * (config.ambient + (1.0 - config.ambient) * cosine);
            }
          }
          sum += value;
        }
        radiance[static_cast<size_t>(v) * static_cast<size_t>(width) + static_cast<size_t>(u)] =
            static_cast<float>(sum / (n * n));
      }
    }
  };
  threads = std::max(1, std::min(threads, height));
  if (threads == 1) {
    render_rows(0, 1);
  } else {
    std::vector<std::thread> workers;
    workers.reserve(static_cast<size_t>(threads));
    for (int w = 0; w < threads; ++w) workers.emplace_back(render_rows, w, threads);
    for (std::thread& worker : workers) worker.join();
  }
  Blur(&radiance, width, height, config.blur_sigma_px);
  ColorImage image;
  image.width = width, image.height = height;
  image.rgb.resize(3 * radiance.size());
  const FastGaussian& gaussian = FastGaussian::Instance();
  const std::uint32_t key = StreamKey(seed, stream);
  for (size_t i = 0; i < radiance.size(); ++i) {
    const double noise = config.noise_sigma * gaussian(Hash32(key, static_cast<std::uint32_t>(i)));
    const double grey = std::clamp(config.exposure * radiance[i] + noise, 0.0, 255.0);
    const auto level = static_cast<std::uint8_t>(std::lround(grey));
    image.rgb[3 * i] = image.rgb[3 * i + 1] = image.rgb[3 * i + 2] = level;
  }
  return image;
}

}  // namespace lkcalib::sim
