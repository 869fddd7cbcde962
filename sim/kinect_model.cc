#include "sim/kinect_model.h"

#include <emmintrin.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

#include "sim/counter_random.h"
#include "sim/depth_rays.h"
#include "sim/kinect_tile.h"

namespace lkcalib::sim {

using internal::FillTile;
using internal::ForEachTileRow;
using internal::InitCoherentContext;
using internal::kTile;
using internal::RayTile;
using internal::TileRaysOf;

bool DepthCameraConfig::Check(std::string* error) const {
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192) {
    *error = "depth_camera.width/height: expected 1..8192 pixels";
    return false;
  }
  if (!(fx > 0 && fy > 0 && baseline > 0 && subpixel_steps > 0)) {
    *error = "depth_camera: expected fx, fy, baseline, subpixel_steps > 0";
    return false;
  }
  if (!(min_range > 0 && max_range > min_range && max_range <= 65.0)) {
    *error = "depth_camera.min_range/max_range: expected 0 < min < max <= 65 m";
    return false;
  }
  if (!(unit_fx >= 0 && unit_fy >= 0 && std::isfinite(unit_disparity_offset_px))) {
    *error = "depth_camera.unit_fx/unit_fy: expected >= 0 (0 = nominal)";
    return false;
  }
  if (distortion_map && (distortion_map->width != width || distortion_map->height != height)) {
    *error = "depth_camera.disparity_distortion: expected a map of the image's " +
             std::to_string(width) + " x " + std::to_string(height) + ", got " +
             std::to_string(distortion_map->width) + " x " + std::to_string(distortion_map->height);
    return false;
  }
  if (!(disparity_noise_px >= 0 && lateral_jitter_px >= 0)) {
    *error = "depth_camera: expected non-negative noise";
    return false;
  }
  if (lateral_jitter_mode != "edge" && lateral_jitter_mode != "ray") {
    *error = "depth_camera.lateral_jitter_mode: expected edge or ray";
    return false;
  }
  return true;
}

double QuantisedDepth(double z, double disparity_error_px, const DepthCameraConfig& config,
                      int* subpixel_disparity) {
  *subpixel_disparity = 0;
  if (!(z > 0.0) || !std::isfinite(z)) return 0.0;
  const double bf = config.baseline * config.fx;
  // Single precision, exactly as the renderer computes it per pixel: s b f / z + s e.
  const float steps = static_cast<float>(config.subpixel_steps);
  const float scaled = steps * static_cast<float>(bf) / static_cast<float>(z) +
                       steps * static_cast<float>(disparity_error_px);
  if (!(scaled > 0.5f) || !(scaled < 1e9f)) return 0.0;
  // Round half up; scaled > 0.5 here, so the cast is a floor of a positive number.
  const long k = static_cast<long>(scaled + 0.5f);  // NOLINT(bugprone-incorrect-roundings)
  const double quantised = bf * config.subpixel_steps / static_cast<double>(k);
  if (quantised < config.min_range || quantised > config.max_range) return 0.0;
  *subpixel_disparity = static_cast<int>(k);
  return quantised;
}

DepthFrame RenderDepthFrame(const Scene& scene, const RigidTransform& world_from_depth,
                            const DepthCameraConfig& config, std::uint64_t seed,
                            std::uint64_t stream, int threads) {
  DepthFrame frame;
  RenderDepthFrame(scene, world_from_depth, config, seed, stream, threads, &frame);
  return frame;
}

void RenderDepthFrame(const Scene& scene, const RigidTransform& world_from_depth,
                      const DepthCameraConfig& config, std::uint64_t seed, std::uint64_t stream,
                      int threads, DepthFrame* output, const DepthOutputs& outputs) {
  DepthFrame& frame = *output;
  frame.width = config.width;
  frame.height = config.height;
  const size_t pixels = static_cast<size_t>(config.width) * config.height;
  // Every pixel is written below (no fill needed), unless only a region is rendered.
  frame.depth_mm.resize(pixels);
  frame.raw_disparity.resize(outputs.raw_disparity ? pixels : 0);
  frame.target_mask.resize(outputs.target_mask ? pixels : 0);
  int region_u0 = 0, region_v0 = 0, region_u1 = config.width - 1, region_v1 = config.height - 1;
  if (outputs.region) {
    std::fill(frame.depth_mm.begin(), frame.depth_mm.end(), 0);
    std::fill(frame.raw_disparity.begin(), frame.raw_disparity.end(), 2047);
    std::fill(frame.target_mask.begin(), frame.target_mask.end(), 0);
    region_u0 = std::max(0, (*outputs.region)[0]);
    region_v0 = std::max(0, (*outputs.region)[1]);
    region_u1 = std::min(config.width - 1, (*outputs.region)[2]);
    region_v1 = std::min(config.height - 1, (*outputs.region)[3]);
  }
  const int first_tile_row = region_v0 / kTile, last_tile_row = region_v1 / kTile;
  const int first_tile_column = region_u0 / kTile, last_tile_column = region_u1 / kTile;
  const bool want_raw = outputs.raw_disparity, want_mask = outputs.target_mask;
  const FastGaussian& gaussian = FastGaussian::Instance();
  const int tile_rows = (config.height + kTile - 1) / kTile;
  const std::uint32_t jitter_key = StreamKey(seed, 4 * stream);
  const std::uint32_t noise_key = StreamKey(seed, 4 * stream + 1);  // axial noise
  const float jitter_sigma = static_cast<float>(config.lateral_jitter_px);
  const Eigen::Matrix3d depth_from_world_rotation = world_from_depth.rotation.transpose();

  // Every valid output is one of a few hundred levels z_k = b f s / k (s = subpixel
  // steps): tabulate millimetres and raw values once instead of per pixel.
  const double bf = config.baseline * config.fx;
  const int max_level =
      static_cast<int>(std::ceil(bf * config.subpixel_steps / config.min_range)) + 2;
  std::vector<std::uint16_t> level_mm(max_level + 1, 0), level_raw(max_level + 1, 2047);
  for (int k = 1; k <= max_level; ++k) {
    int check = 0;
    const double z = QuantisedDepth(bf * config.subpixel_steps / k, 0.0, config, &check);
    if (z <= 0.0 || check != k) continue;
    level_mm[k] = static_cast<std::uint16_t>(std::lround(z * 1000.0));
    const int raw = config.raw_offset - k;  // 2047 (invalid) where level_mm is 0
    level_raw[k] = (raw >= 0 && raw < 2047) ? static_cast<std::uint16_t>(raw) : 2047;
  }
  std::vector<std::uint8_t> is_target;
  // Per geometry, its rectangle in float: where the edge mode's own-ray point may lie.
  struct Bounds {
    Eigen::Matrix3f surface_from_world = Eigen::Matrix3f::Identity();
    Eigen::Vector3f origin = Eigen::Vector3f::Zero();
    float width = 0.0f, height = 0.0f;
  };
  std::vector<Bounds> bounds;
  // Per geometry, its exact plane (internal::SnapTileHits): normal and n . origin.
  std::vector<double> exact_planes;
  for (unsigned id = 0; scene.IsValidGeometry(id); ++id) {
    is_target.push_back(scene.IsTarget(id) ? 255 : 0);
    Bounds b;
    if (const Rectangle* rectangle = scene.RectangleOf(id)) {
      b.surface_from_world = rectangle->world_from_surface.rotation.transpose().cast<float>();
      b.origin = rectangle->world_from_surface.translation.cast<float>();
      b.width = static_cast<float>(rectangle->width);
      b.height = static_cast<float>(rectangle->height);
      const Eigen::Vector3d n = rectangle->world_from_surface.rotation.col(2);
      exact_planes.insert(exact_planes.end(),
                          {n.x(), n.y(), n.z(), n.dot(rectangle->world_from_surface.translation)});
    } else {
      exact_planes.insert(exact_planes.end(), 4, std::nan(""));
    }
    bounds.push_back(b);
  }
  const Bounds* const bounds_of_geometry = bounds.data();
  const double steps = config.subpixel_steps;

  // Raw pointers: the output buffers cannot alias the tables, and the compiler cannot
  // know that through the vectors.
  const std::uint16_t* const mm_of_level = level_mm.data();
  const std::uint16_t* const raw_of_level = level_raw.data();
  const std::uint8_t* const target_of_geometry = is_target.data();
  const double* const cells = gaussian.cells();
  const float* const coarse = gaussian.coarse_cells();
  // The draws' tables scaled once a frame: jitter in px, disparity noise (plus the unit's
  // offset) in subpixel steps, so a lane costs one load each.
  std::array<float, 1024> jitter_table{}, noise_table{};
  for (int i = 0; i < 1024; ++i) {
    jitter_table[i] = static_cast<float>(config.lateral_jitter_px) * coarse[i];
    noise_table[i] = static_cast<float>(config.subpixel_steps) *
                     (static_cast<float>(config.unit_disparity_offset_px) +
                      static_cast<float>(config.disparity_noise_px) * coarse[i]);
  }
  std::uint16_t* const depth_out = frame.depth_mm.data();
  std::uint16_t* const raw_out = frame.raw_disparity.data();
  std::uint8_t* const mask_out = frame.target_mask.data();
  const int width = config.width;

  // The unit measures disparity with its own focal length and offset; the levels above
  // convert with the nominal ones.
  const float bf_f =
      static_cast<float>(config.baseline * (config.unit_fx > 0 ? config.unit_fx : config.fx));
  const float steps_bf = static_cast<float>(steps) * bf_f;
  const float max_scaled = static_cast<float>(max_level) + 0.5f;
  const bool axial = config.nguyen_axial_noise;
  // Edge mode: the jittered ray picks the surface, the pixel's own ray gives the depth.
  const bool edge_jitter = jitter_sigma > 0 && config.lateral_jitter_mode == "edge";
  // The frame's rays (sim/depth_rays.h), for both paths.
  const internal::TileRays rays = TileRaysOf(world_from_depth, config);

  // The AVX-512 tiles (sim/kinect_tile.h): the same bits sixteen lanes at a time, for
  // full tiles without the axial noise option.
  const bool wide = !axial && !config.distortion_map && internal::UseAvx512Tiles();
  const DisparityDistortion* const distortion = config.distortion_map.get();
  internal::TileConstants wide_tile;
  std::vector<float> bound_fields[11];
  std::vector<std::int32_t> mm_of_level32, raw_of_level32, target_of_geometry32;
  if (wide) {
    wide_tile.rays = rays;
    wide_tile.width = width;
    wide_tile.jitter_key = jitter_key;
    wide_tile.jitter_table = jitter_table.data();
    wide_tile.noise_table = noise_table.data();
    wide_tile.jitter = jitter_sigma > 0;
    wide_tile.edge = edge_jitter;
    for (const Bounds& b : bounds) {
      for (int e = 0; e < 6; ++e) bound_fields[e].push_back(b.surface_from_world(e / 3, e % 3));
      for (int e = 0; e < 3; ++e) bound_fields[6 + e].push_back(b.origin(e));
      bound_fields[9].push_back(b.width);
      bound_fields[10].push_back(b.height);
    }
    for (int k = 0; k < 11; ++k) wide_tile.bounds[k] = bound_fields[k].data();
    wide_tile.exact_planes = exact_planes.data();
    wide_tile.steps_bf = steps_bf;
    wide_tile.max_scaled = max_scaled;
    mm_of_level32.assign(level_mm.begin(), level_mm.end());
    raw_of_level32.assign(level_raw.begin(), level_raw.end());
    target_of_geometry32.assign(is_target.begin(), is_target.end());
    wide_tile.mm_of_level = mm_of_level32.data();
    wide_tile.raw_of_level = raw_of_level32.data();
    wide_tile.target_of_geometry = target_of_geometry32.data();
    wide_tile.depth_out = depth_out;
    wide_tile.raw_out = want_raw ? raw_out : nullptr;
    wide_tile.mask_out = want_mask ? mask_out : nullptr;
  }

  // Pointers captured by value: no reload through the closure in the inner loops.
  ForEachTileRow(tile_rows, threads, [=, &scene, &config, &wide_tile](int tile_row) {
    if (tile_row < first_tile_row || tile_row > last_tile_row) return;
    RTCIntersectContext context;
    InitCoherentContext(&context);
    RayTile tile;
    float jitter_u[16], jitter_v[16], disparity_noise[16], scaled[16];
    std::uint32_t jitter_bits[16], noise_bits[16];
    for (int tile_column = first_tile_column; tile_column <= last_tile_column; ++tile_column) {
      const int u0 = tile_column * kTile, v0 = tile_row * kTile;
      if (wide && u0 + kTile <= width && v0 + kTile <= config.height) {
        internal::RenderTileAvx512(wide_tile, scene.handle(), &context, &tile.rayhit, tile.valid,
                                   u0, v0);
        continue;
      }
      // Integer hashing for the 16 lanes first (vectorisable), then the table loads. One
      // 32-bit draw gives the two jitter offsets and the disparity noise (three 10-bit
      // cells of 1024 quantiles); the axial noise, when on, has its own draw.
      for (int row = 0; row < kTile; ++row) {  // a tile row is 4 consecutive pixels
        Hash32x4(jitter_key, static_cast<std::uint32_t>((v0 + row) * width + u0),
                 jitter_bits + static_cast<std::ptrdiff_t>(4 * row));
      }
      for (int i = 0; i < 16; ++i) {
        jitter_u[i] = jitter_table[jitter_bits[i] >> 22];
        jitter_v[i] = jitter_table[(jitter_bits[i] >> 12) & 0x3FF];
        disparity_noise[i] = noise_table[(jitter_bits[i] >> 2) & 0x3FF];
      }
      FillTile(rays, width, config.height, u0, v0, jitter_sigma > 0 ? jitter_u : nullptr,
               jitter_sigma > 0 ? jitter_v : nullptr, &tile);
      rtcIntersect16(tile.valid, scene.handle(), &context, &tile.rayhit);
      internal::SnapTileHits(exact_planes.data(), &tile.rayhit, tile.valid);
      if (edge_jitter) {
        // The pixel's own ray o + s d0 meets the tangent plane of the surface the jittered
        // ray o + t dj hit (normal n) at s = t (n . dj) / (n . d0); both directions have
        // z = 1 in the depth frame, so s is the depth. At grazing incidence (the ratio far
        // from 1) the jittered depth is kept; so it is when the own ray's point is off the
        // surface (past its edge): the pixel then shows the edge the jitter moved onto it,
        // at the edge's depth, and never a point of the plane's extension in free space
        // (the underside of a table top seen from below would put points in front of it).
        // Four lanes at a time in SSE2, each operation the one Eigen did in scalar (its sums
        // of three products as x0 + (x1 + x2)), so the bits are the same; the lanes the
        // test rejects keep their depth through a select.
        RTCRay16& ray = tile.rayhit.ray;
        const RTCHit16& hit = tile.rayhit.hit;
        for (int q = 0; q < 16; q += 4) {
          // The lanes' rectangles straight into registers (a vector load of values just
          // stored one by one would wait for store forwarding).
          const Bounds* lane_bounds[4];
          std::int32_t lane_hit[4];
          for (int k = 0; k < 4; ++k) {
            const int i = q + k;
            const bool hits = tile.valid[i] && hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
            lane_hit[k] = hits ? -1 : 0;
            lane_bounds[k] = &bounds_of_geometry[hits ? hit.geomID[i] : 0];
          }
          // Usually the four lanes see one surface: then one value for all.
          const bool one_surface = lane_bounds[0] == lane_bounds[1] &&
                                   lane_bounds[0] == lane_bounds[2] &&
                                   lane_bounds[0] == lane_bounds[3];
          const auto gather = [&lane_bounds, one_surface](auto field) {
            if (one_surface) return _mm_set1_ps(field(*lane_bounds[0]));
            return _mm_setr_ps(field(*lane_bounds[0]), field(*lane_bounds[1]),
                               field(*lane_bounds[2]), field(*lane_bounds[3]));
          };
          __m128 m[6], o[3];
          for (int e = 0; e < 6; ++e)
            m[e] = gather([e](const Bounds& b) { return b.surface_from_world(e / 3, e % 3); });
          for (int e = 0; e < 3; ++e) o[e] = gather([e](const Bounds& b) { return b.origin(e); });
          const __m128 w = gather([](const Bounds& b) { return b.width; });
          const __m128 h = gather([](const Bounds& b) { return b.height; });
          const auto sum3 = [](__m128 x0, __m128 x1, __m128 x2) {
            return _mm_add_ps(x0, _mm_add_ps(x1, x2));
          };
          const __m128 zero = _mm_setzero_ps();
          const __m128 a_u = _mm_mul_ps(_mm_loadu_ps(jitter_u + q), _mm_set1_ps(rays.inv_fx));
          const __m128 a_v = _mm_mul_ps(_mm_loadu_ps(jitter_v + q), _mm_set1_ps(rays.inv_fy));
          __m128 own[3], dir[3];
          const float* const dirs[3] = {ray.dir_x, ray.dir_y, ray.dir_z};
          for (int e = 0; e < 3; ++e) {  // own = jittered - R (a_u, a_v, 0)
            dir[e] = _mm_load_ps(dirs[e] + q);
            own[e] = _mm_sub_ps(dir[e], sum3(_mm_mul_ps(_mm_set1_ps(rays.rotation[e][0]), a_u),
                                             _mm_mul_ps(_mm_set1_ps(rays.rotation[e][1]), a_v),
                                             _mm_mul_ps(_mm_set1_ps(rays.rotation[e][2]), zero)));
          }
          const __m128 n_x = _mm_load_ps(hit.Ng_x + q), n_y = _mm_load_ps(hit.Ng_y + q),
                       n_z = _mm_load_ps(hit.Ng_z + q);
          const __m128 along_jittered =
              sum3(_mm_mul_ps(n_x, dir[0]), _mm_mul_ps(n_y, dir[1]), _mm_mul_ps(n_z, dir[2]));
          const __m128 along_own =
              sum3(_mm_mul_ps(n_x, own[0]), _mm_mul_ps(n_y, own[1]), _mm_mul_ps(n_z, own[2]));
          const __m128 ratio =
              _mm_and_ps(_mm_cmpneq_ps(along_own, zero), _mm_div_ps(along_jittered, along_own));
          const __m128 tfar = _mm_load_ps(ray.tfar + q);
          const __m128 s = _mm_mul_ps(tfar, ratio);
          const float* const origins[3] = {ray.org_x, ray.org_y, ray.org_z};
          __m128 p[3];
          for (int e = 0; e < 3; ++e) {
            p[e] = _mm_sub_ps(_mm_add_ps(_mm_load_ps(origins[e] + q), _mm_mul_ps(s, own[e])), o[e]);
          }
          const __m128 local_x =
              sum3(_mm_mul_ps(m[0], p[0]), _mm_mul_ps(m[1], p[1]), _mm_mul_ps(m[2], p[2]));
          const __m128 local_y =
              sum3(_mm_mul_ps(m[3], p[0]), _mm_mul_ps(m[4], p[1]), _mm_mul_ps(m[5], p[2]));
          const __m128 slack = _mm_set1_ps(1e-4f);  // m, float rounding at the border
          const __m128 minus_slack = _mm_set1_ps(-1e-4f);
          __m128 keep =
              _mm_castsi128_ps(_mm_setr_epi32(lane_hit[0], lane_hit[1], lane_hit[2], lane_hit[3]));
          keep = _mm_and_ps(keep, _mm_and_ps(_mm_cmpgt_ps(ratio, _mm_set1_ps(0.5f)),
                                             _mm_cmplt_ps(ratio, _mm_set1_ps(2.0f))));
          keep = _mm_and_ps(keep, _mm_and_ps(_mm_cmpge_ps(local_x, minus_slack),
                                             _mm_cmple_ps(local_x, _mm_add_ps(w, slack))));
          keep = _mm_and_ps(keep, _mm_and_ps(_mm_cmpge_ps(local_y, minus_slack),
                                             _mm_cmple_ps(local_y, _mm_add_ps(h, slack))));
          _mm_store_ps(ray.tfar + q, _mm_or_ps(_mm_and_ps(keep, s), _mm_andnot_ps(keep, tfar)));
        }
      }
      if (axial) {
        for (int i = 0; i < 16; ++i) {
          noise_bits[i] = Hash32(
              noise_key, static_cast<std::uint32_t>((v0 + i / kTile) * width + u0 + i % kTile));
        }
        for (int i = 0; i < 16; ++i) {
          if (!tile.valid[i] || tile.rayhit.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
          const int u = u0 + i % kTile, v = v0 + i / kTile;
          const double z = tile.rayhit.ray.tfar[i];
          // Incidence from the geometric normal, in the depth frame.
          const Eigen::Vector3d normal =
              depth_from_world_rotation * Eigen::Vector3d(tile.rayhit.hit.Ng_x[i],
                                                          tile.rayhit.hit.Ng_y[i],
                                                          tile.rayhit.hit.Ng_z[i]);
          const Eigen::Vector3d direction((u - config.cx) / config.fx, (v - config.cy) / config.fy,
                                          1.0);
          const double cos_theta = std::abs(normal.normalized().dot(direction.normalized()));
          const double theta = std::acos(std::min(1.0, cos_theta));
          double sigma = 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4);
          if (theta > 60.0 * 3.14159265358979323846 / 180.0) {
            const double rest = 3.14159265358979323846 / 2 - theta;
            sigma += 0.0001 / std::sqrt(z) * theta * theta / std::max(rest * rest, 1e-6);
          }
          tile.rayhit.ray.tfar[i] =
              static_cast<float>(z + sigma * cells[(noise_bits[i] >> 4) & 0xFFF]);
        }
      }
      // k = round(s (b f / z + noise)) for the 16 lanes (misses have z = inf: 0 + noise).
      for (int i = 0; i < 16; ++i) {
        scaled[i] = steps_bf / tile.rayhit.ray.tfar[i] + disparity_noise[i];
      }
      if (distortion) {  // the unit's fixed pattern, on the raw value raw_offset - k
        for (int i = 0; i < 16; ++i) {
          const int u = u0 + i % kTile, v = v0 + i / kTile;
          if (u >= width || v >= config.height ||
              tile.rayhit.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID)
            continue;
          const double raw = config.raw_offset - static_cast<double>(scaled[i]);
          scaled[i] = static_cast<float>(config.raw_offset - DistortedRaw(*distortion, u, v, raw));
        }
      }
      // Level 0 is the invalid one (0 mm, raw 2047); misses and out-of-range give it.
      int level[16];
      for (int i = 0; i < 16; ++i) {
        const bool hit = tile.rayhit.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
        const bool in_range = hit && scaled[i] > 0.5f && scaled[i] < max_scaled;
        // Round half up: scaled > 0.5 here, so the cast is the floor of a positive number.
        // NOLINTNEXTLINE(bugprone-incorrect-roundings)
        level[i] = in_range ? static_cast<int>(scaled[i] + 0.5f) : 0;
      }
      const bool full_tile = u0 + kTile <= width && v0 + kTile <= config.height;
      if (full_tile && !want_raw && !want_mask) {
        // The common case of a sensor-only frame: four stores of four pixels.
        for (int row = 0; row < kTile; ++row) {
          std::uint16_t* out = depth_out + static_cast<size_t>(v0 + row) * width + u0;
          for (int column = 0; column < kTile; ++column)
            out[column] = mm_of_level[level[row * kTile + column]];
        }
        continue;
      }
      for (int row = 0; row < kTile; ++row) {
        if (v0 + row >= config.height) break;
        const size_t row_start = static_cast<size_t>(v0 + row) * width + u0;
        const int columns = std::min(kTile, width - u0);
        for (int column = 0; column < columns; ++column) {
          const int i = row * kTile + column;
          depth_out[row_start + column] = mm_of_level[level[i]];
          if (want_raw) raw_out[row_start + column] = raw_of_level[level[i]];
          if (want_mask) {
            // Target mask from the surface hit, whatever the depth's validity.
            const unsigned geometry = tile.rayhit.hit.geomID[i];
            mask_out[row_start + column] =
                geometry != RTC_INVALID_GEOMETRY_ID ? target_of_geometry[geometry] : 0;
          }
        }
      }
    }
  });
}

double DistortedRaw(const DisparityDistortion& distortion, int u, int v, double raw) {
  // f(d) = d + beta exp(alpha0 - alpha1 d) - raw, f'(d) = 1 - alpha1 beta exp(...): the
  // decay is slow (alpha1 beta ~ 1e-2), so Newton from d = raw converges in a few steps (at
  // once where beta is unknown: At is 0 there).
  double d = raw;
  for (int iteration = 0; iteration < 6; ++iteration) {
    const double e = distortion.At(u, v, d);
    const double step = (d + e - raw) / (1.0 - distortion.alpha1 * e);
    d -= step;
    if (std::abs(step) < 1e-9) break;
  }
  return d;
}

}  // namespace lkcalib::sim
