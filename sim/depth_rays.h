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

// Fills a 4x4 tile of primary rays at pixel (u0, v0) of a width x height frame; direction
// z = 1 in the depth frame so that the hit distance is the depth z. Jitter offsets in px,
// or null. The rotation's rows are summed r0 x + (r1 y + r2 1), the order of Eigen's
// Matrix3f product the committed captures were made with (the AVX-512 tile's too).
inline void FillTile(const TileRays& rays, int width, int height, int u0, int v0,
                     const float* jitter_u, const float* jitter_v, RayTile* tile) {
  RTCRay16& ray = tile->rayhit.ray;
  for (int i = 0; i < 16; ++i) {
    const int u = u0 + i % kTile, v = v0 + i / kTile;
    tile->valid[i] = (u < width && v < height) ? -1 : 0;
    const float du = jitter_u ? jitter_u[i] : 0.0f, dv = jitter_v ? jitter_v[i] : 0.0f;
    const float x = (u + du - rays.cx) * rays.inv_fx, y = (v + dv - rays.cy) * rays.inv_fy;
    float direction[3];
    for (int e = 0; e < 3; ++e) {
      const float* const r = rays.rotation[e];
      direction[e] = r[0] * x + (r[1] * y + r[2] * 1.0f);
    }
    ray.org_x[i] = rays.origin[0];
    ray.org_y[i] = rays.origin[1];
    ray.org_z[i] = rays.origin[2];
    ray.dir_x[i] = direction[0];
    ray.dir_y[i] = direction[1];
    ray.dir_z[i] = direction[2];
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

// A frame's ray constants (FillTile's and the AVX-512 tile's): the rotation and origin in
// float, the unit's pinhole (its own focal length when set).
TileRays TileRaysOf(const RigidTransform& world_from_depth, const DepthCameraConfig& config);

}  // namespace internal
}  // namespace lkcalib::sim
