// The depth camera's primary rays (sim/kinect_model.h's pinhole, the unit's own focal
// length when set): 4 x 4 tiles of 16 rays with direction z = 1 in the depth frame, so
// that a hit's distance is its depth, cast with one rtcIntersect16 a tile (coherent).
// The Kinect model renders through them; CastBareDepthRays casts them bare, the
// benchmarks' yardstick of what ray casting alone costs.
#pragma once

#include <embree3/rtcore.h>

#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <thread>
#include <vector>

#include "sim/kinect_model.h"
#include "sim/kinect_tile.h"

namespace lkcalib::sim {

// The frame's rays with rtcIntersect16 and nothing else; the hit distances (inf for
// misses), row-major. Made as the renderer makes them (sixteen lanes at a time where it
// does).
void CastBareDepthRays(const Scene& scene, const RigidTransform& world_from_depth,
                       const DepthCameraConfig& config, std::vector<float>* distances);

namespace internal {

constexpr int kTile = 4;  // 4x4 = 16 rays, one rtcIntersect16

struct RayTile {
  RTCRayHit16 rayhit;
  alignas(64) int valid[16];
};

// Fills a 4x4 tile of primary rays at pixel (u0, v0); direction z = 1 in the depth frame
// so that the hit distance is the depth z. Jitter offsets in px, or null.
inline void FillTile(const RigidTransform& world_from_depth, const DepthCameraConfig& config,
                     int u0, int v0, const float* jitter_u, const float* jitter_v, RayTile* tile) {
  const Eigen::Matrix3f rotation = world_from_depth.rotation.cast<float>();
  const Eigen::Vector3f origin = world_from_depth.translation.cast<float>();
  // Rays through the unit's true pinhole (its own focal length when set).
  const float inv_fx = static_cast<float>(1.0 / (config.unit_fx > 0 ? config.unit_fx : config.fx));
  const float inv_fy = static_cast<float>(1.0 / (config.unit_fy > 0 ? config.unit_fy : config.fy));
  RTCRay16& ray = tile->rayhit.ray;
  for (int i = 0; i < 16; ++i) {
    const int u = u0 + i % kTile, v = v0 + i / kTile;
    tile->valid[i] = (u < config.width && v < config.height) ? -1 : 0;
    const float du = jitter_u ? jitter_u[i] : 0.0f, dv = jitter_v ? jitter_v[i] : 0.0f;
    const Eigen::Vector3f direction_in_depth((u + du - static_cast<float>(config.cx)) * inv_fx,
                                             (v + dv - static_cast<float>(config.cy)) * inv_fy,
                                             1.0f);
    const Eigen::Vector3f direction = rotation * direction_in_depth;
    ray.org_x[i] = origin.x();
    ray.org_y[i] = origin.y();
    ray.org_z[i] = origin.z();
    ray.dir_x[i] = direction.x();
    ray.dir_y[i] = direction.y();
    ray.dir_z[i] = direction.z();
    ray.tnear[i] = 0.0f;
    ray.tfar[i] = std::numeric_limits<float>::infinity();
    ray.mask[i] = 0xFFFFFFFFu;
    ray.time[i] = 0.0f;
    ray.flags[i] = 0;
    tile->rayhit.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    tile->rayhit.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
}

inline void InitCoherentContext(RTCIntersectContext* context) {
  rtcInitIntersectContext(context);
  context->flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
}

// Runs body(tile_row) over the rows of tiles on `threads` threads (interleaved rows).
template <typename Body>
void ForEachTileRow(int tile_rows, int threads, const Body& body) {
  threads = std::max(1, std::min(threads, tile_rows));
  if (threads == 1) {
    for (int row = 0; row < tile_rows; ++row) body(row);
    return;
  }
  std::vector<std::thread> workers;
  workers.reserve(threads);
  for (int w = 0; w < threads; ++w) {
    workers.emplace_back([&, w] {
      for (int row = w; row < tile_rows; row += threads) body(row);
    });
  }
  for (std::thread& worker : workers) worker.join();
}

// FillTile's constants for the AVX-512 tiles (sim/kinect_tile.h).
TileRays TileRaysOf(const RigidTransform& world_from_depth, const DepthCameraConfig& config);

}  // namespace internal
}  // namespace lkcalib::sim
