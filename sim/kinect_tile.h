// The Kinect model's 4x4 tile (sim/kinect_model.h) sixteen lanes at a time in AVX-512: the
// per-pixel draws (Hash32 of the pixel's index, three 10-bit cells), the primary rays,
// the edge mode's test, the 1/8 px quantisation and the stores, each lane's operations
// the ones of the portable path in kinect_model.cc (the same IEEE single-precision
// operations in the same order, no fused multiply-add: this file is compiled with
// -ffp-contract=off), so that a frame has the same bits on any machine. Used when the CPU
// has AVX-512F (checked at run time), for full tiles without the axial noise option.
#pragma once

#include <embree3/rtcore.h>

#include <cstdint>

namespace lkcalib::sim::internal {

// A frame's pinhole rays: through the unit's own focal length, rotated into the world.
struct TileRays {
  float cx = 0, cy = 0, inv_fx = 0, inv_fy = 0;
  float rotation[3][3] = {};  // world_from_depth
  float origin[3] = {};
};

// Everything a frame's tiles share.
struct TileConstants {
  TileRays rays;
  int width = 0;
  std::uint32_t jitter_key = 0;
  const float* jitter_table = nullptr;  // 1024 cells, px
  const float* noise_table = nullptr;   // 1024 cells, subpixel steps (plus the unit's offset)
  bool jitter = false;                  // rays jittered laterally
  bool edge = false;                    // the edge mode's test on the jittered hit
  // Per geometry, its rectangle: rows 0 and 1 of surface_from_world (6), the origin (3),
  // width, height.
  const float* bounds[11] = {};
  // Per geometry, its exact plane in world coordinates: the unit normal (3) and n . p for a
  // point p on it (4 doubles; NaN when the geometry is not a rectangle): SnapTileHits.
  const double* exact_planes = nullptr;
  float steps_bf = 0, max_scaled = 0;
  const std::int32_t* mm_of_level = nullptr;
  const std::int32_t* raw_of_level = nullptr;
  const std::int32_t* target_of_geometry = nullptr;
  std::uint16_t* depth_out = nullptr;
  std::uint16_t* raw_out = nullptr;  // null: not wanted
  std::uint8_t* mask_out = nullptr;  // null: not wanted
};

// True when the CPU (and the OS) run AVX-512F, unless LKCALIB_SIM_PORTABLE is set in the
// environment (then the portable path runs everywhere: tests compare the two).
bool UseAvx512Tiles();

// Each hit lane's distance and normal replaced by its surface's exact plane's (the distance
// t = (n . p - n . o) / (n . d) in double from the ray's float origin and direction, then
// rounded to float; the normal the plane's unit normal), as Scene::Intersect refines a
// single ray. Embree's own tfar and Ng differ in their last bits with the kernel its CPU
// dispatch picks (AVX-512, AVX2, SSE: approximate reciprocals, fused multiply-adds), and a
// depth quantised to millimetres flips where they do; this is the same scalar code on every
// path and CPU. Called by both tile paths right after rtcIntersect16.
void SnapTileHits(const double* exact_planes, RTCRayHit16* rayhit, const int* valid);

// One full tile at pixel (u0, v0) into the constants' outputs. `rayhit` and `valid`:
// 64-byte aligned scratch.
void RenderTileAvx512(const TileConstants& constants, RTCScene scene, RTCIntersectContext* context,
                      RTCRayHit16* rayhit, int* valid, int u0, int v0);

// The bare benchmark's tile: the rays, rtcIntersect16, the hit distances (inf for misses)
// into distances[v * width + u].
void CastBareTileAvx512(const TileRays& rays, RTCScene scene, RTCIntersectContext* context,
                        RTCRayHit16* rayhit, int* valid, int u0, int v0, int width,
                        float* distances);

}  // namespace lkcalib::sim::internal
