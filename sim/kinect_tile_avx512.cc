// GCC 12's AVX-512 headers trip -Wuninitialized on their own _mm512_undefined_* idiom
// (GCC bug 105593): silenced for them only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop

#include <cstddef>
#include <cstdlib>
#include <cstring>

#include "sim/kinect_tile.h"

namespace lkcalib::sim::internal {

bool UseAvx512Tiles() {
  static const bool cpu = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") != 0;
  }();
  return cpu && std::getenv("LKCALIB_SIM_PORTABLE") == nullptr;
}

namespace {

#define LKCALIB_AVX512 __attribute__((target("avx512f"), always_inline)) inline

// a0 + (a1 + a2): the order of Eigen's three-term sums (redux of a 3-vector) that the
// portable path computes with.
LKCALIB_AVX512 __m512 Sum3(__m512 a0, __m512 a1, __m512 a2) {
  return _mm512_add_ps(a0, _mm512_add_ps(a1, a2));
}

// Hash32 (counter_random.h) of the tile's sixteen pixel indices.
LKCALIB_AVX512 __m512i TileHash(std::uint32_t key, int width, int u0, int v0) {
  const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const __m512i column = _mm512_and_epi32(lane, _mm512_set1_epi32(3));
  const __m512i row = _mm512_srli_epi32(lane, 2);
  const __m512i counter = _mm512_add_epi32(
      _mm512_mullo_epi32(_mm512_add_epi32(_mm512_set1_epi32(v0), row), _mm512_set1_epi32(width)),
      _mm512_add_epi32(_mm512_set1_epi32(u0), column));
  __m512i x = _mm512_xor_epi32(
      _mm512_set1_epi32(static_cast<int>(key)),
      _mm512_mullo_epi32(counter, _mm512_set1_epi32(static_cast<int>(0x9E3779B9u))));
  x = _mm512_xor_epi32(x, _mm512_srli_epi32(x, 16));
  x = _mm512_mullo_epi32(x, _mm512_set1_epi32(0x7FEB352D));
  x = _mm512_xor_epi32(x, _mm512_srli_epi32(x, 15));
  x = _mm512_mullo_epi32(x, _mm512_set1_epi32(static_cast<int>(0x846CA68Bu)));
  return _mm512_xor_epi32(x, _mm512_srli_epi32(x, 16));
}

// FillTile's rays (sim/depth_rays.h): direction ((u + du - cx) / fx, (v + dv - cy) / fy, 1)
// rotated into the world, from the depth frame's origin; all sixteen lanes valid.
LKCALIB_AVX512 void FillTile(const TileRays& rays, int u0, int v0, __m512 du, __m512 dv,
                             RTCRayHit16* rayhit, int* valid, __m512 direction[3]) {
  const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const __m512 u = _mm512_cvtepi32_ps(
      _mm512_add_epi32(_mm512_set1_epi32(u0), _mm512_and_epi32(lane, _mm512_set1_epi32(3))));
  const __m512 v =
      _mm512_cvtepi32_ps(_mm512_add_epi32(_mm512_set1_epi32(v0), _mm512_srli_epi32(lane, 2)));
  const __m512 x = _mm512_mul_ps(_mm512_sub_ps(_mm512_add_ps(u, du), _mm512_set1_ps(rays.cx)),
                                 _mm512_set1_ps(rays.inv_fx));
  const __m512 y = _mm512_mul_ps(_mm512_sub_ps(_mm512_add_ps(v, dv), _mm512_set1_ps(rays.cy)),
                                 _mm512_set1_ps(rays.inv_fy));
  const __m512 one = _mm512_set1_ps(1.0f);
  RTCRay16& ray = rayhit->ray;
  float* const dirs[3] = {ray.dir_x, ray.dir_y, ray.dir_z};
  float* const origins[3] = {ray.org_x, ray.org_y, ray.org_z};
  for (int e = 0; e < 3; ++e) {
    direction[e] = Sum3(_mm512_mul_ps(_mm512_set1_ps(rays.rotation[e][0]), x),
                        _mm512_mul_ps(_mm512_set1_ps(rays.rotation[e][1]), y),
                        _mm512_mul_ps(_mm512_set1_ps(rays.rotation[e][2]), one));
    _mm512_store_ps(dirs[e], direction[e]);
    _mm512_store_ps(origins[e], _mm512_set1_ps(rays.origin[e]));
  }
  const __m512i all = _mm512_set1_epi32(-1);
  _mm512_store_ps(ray.tnear, _mm512_setzero_ps());
  _mm512_store_ps(ray.tfar, _mm512_set1_ps(__builtin_inff()));
  _mm512_store_si512(ray.mask, all);
  _mm512_store_ps(ray.time, _mm512_setzero_ps());
  _mm512_store_si512(ray.flags, _mm512_setzero_si512());
  _mm512_store_si512(rayhit->hit.geomID, all);  // RTC_INVALID_GEOMETRY_ID
  _mm512_store_si512(rayhit->hit.instID[0], all);
  _mm512_store_si512(valid, all);
}

// The tile's 16 values, as 4 rows of 4, into an image of `width` at (u0, v0): each row's
// four values straight from the register (no round trip through memory).
LKCALIB_AVX512 void StoreRows16(__m512i values, int width, int u0, int v0, std::uint16_t* out) {
  const __m256i packed = _mm512_cvtepi32_epi16(values);
  const __m128i rows01 = _mm256_castsi256_si128(packed);
  const __m128i rows23 = _mm256_extracti128_si256(packed, 1);
  std::uint16_t* const first = out + static_cast<std::size_t>(v0) * width + u0;
  // _mm_storel_epi64 stores through an unaligned 64-bit type: no alignment is assumed.
  _mm_storel_epi64(reinterpret_cast<__m128i*>(first), rows01);
  _mm_storel_epi64(reinterpret_cast<__m128i*>(first + width), _mm_unpackhi_epi64(rows01, rows01));
  _mm_storel_epi64(reinterpret_cast<__m128i*>(first + 2 * static_cast<std::size_t>(width)), rows23);
  _mm_storel_epi64(reinterpret_cast<__m128i*>(first + 3 * static_cast<std::size_t>(width)),
                   _mm_unpackhi_epi64(rows23, rows23));
}

LKCALIB_AVX512 void StoreRows8(__m512i values, int width, int u0, int v0, std::uint8_t* out) {
  const __m128i packed = _mm512_cvtepi32_epi8(values);
  std::uint8_t* const first = out + static_cast<std::size_t>(v0) * width + u0;
  alignas(16) std::uint8_t bytes[16];
  _mm_store_si128(reinterpret_cast<__m128i*>(bytes), packed);
  for (int row = 0; row < 4; ++row)
    std::memcpy(first + static_cast<std::size_t>(row) * width,
                bytes + static_cast<std::ptrdiff_t>(4 * row), 4);
}

}  // namespace

__attribute__((target("avx512f"))) void RenderTileAvx512(const TileConstants& c, RTCScene scene,
                                                         RTCIntersectContext* context,
                                                         RTCRayHit16* rayhit, int* valid, int u0,
                                                         int v0) {
  // One 32-bit draw a pixel: two jitter offsets and the disparity noise (three 10-bit cells).
  const __m512i bits = TileHash(c.jitter_key, c.width, u0, v0);
  const __m512i cell = _mm512_set1_epi32(0x3FF);
  const __m512 jitter_u = _mm512_i32gather_ps(_mm512_srli_epi32(bits, 22), c.jitter_table, 4);
  const __m512 jitter_v =
      _mm512_i32gather_ps(_mm512_and_epi32(_mm512_srli_epi32(bits, 12), cell), c.jitter_table, 4);
  const __m512 noise =
      _mm512_i32gather_ps(_mm512_and_epi32(_mm512_srli_epi32(bits, 2), cell), c.noise_table, 4);
  const __m512 zero = _mm512_setzero_ps();
  __m512 direction[3];
  FillTile(c.rays, u0, v0, c.jitter ? jitter_u : zero, c.jitter ? jitter_v : zero, rayhit, valid,
           direction);
  rtcIntersect16(valid, scene, context, rayhit);
  SnapTileHits(c.exact_planes, rayhit, valid);  // scalar, the portable path's code

  RTCRay16& ray = rayhit->ray;
  const RTCHit16& hit = rayhit->hit;
  const __m512i geometry = _mm512_load_si512(hit.geomID);
  const __mmask16 hits = _mm512_cmpneq_epi32_mask(geometry, _mm512_set1_epi32(-1));
  __m512 tfar = _mm512_load_ps(ray.tfar);
  if (c.edge) {
    // The portable path's edge test (kinect_model.cc), lane for lane: the pixel's own ray
    // meets the tangent plane of the surface its jittered ray hit at s = t (n . dj) /
    // (n . d0); kept when the ratio is within (0.5, 2) and the point on the rectangle.
    const __m512i index = _mm512_maskz_mov_epi32(hits, geometry);
    const int first = _mm_cvtsi128_si32(_mm512_castsi512_si128(index));
    const bool one_surface =
        _mm512_cmpeq_epi32_mask(index, _mm512_set1_epi32(first)) == static_cast<__mmask16>(0xFFFF);
    __m512 field[11];
    for (int k = 0; k < 11; ++k) {
      field[k] = one_surface ? _mm512_set1_ps(c.bounds[k][first])
                             : _mm512_i32gather_ps(index, c.bounds[k], 4);
    }
    const __m512 a_u = _mm512_mul_ps(jitter_u, _mm512_set1_ps(c.rays.inv_fx));
    const __m512 a_v = _mm512_mul_ps(jitter_v, _mm512_set1_ps(c.rays.inv_fy));
    __m512 own[3];
    for (int e = 0; e < 3; ++e) {  // own = jittered - R (a_u, a_v, 0)
      own[e] = _mm512_sub_ps(direction[e],
                             Sum3(_mm512_mul_ps(_mm512_set1_ps(c.rays.rotation[e][0]), a_u),
                                  _mm512_mul_ps(_mm512_set1_ps(c.rays.rotation[e][1]), a_v),
                                  _mm512_mul_ps(_mm512_set1_ps(c.rays.rotation[e][2]), zero)));
    }
    const __m512 n_x = _mm512_load_ps(hit.Ng_x), n_y = _mm512_load_ps(hit.Ng_y),
                 n_z = _mm512_load_ps(hit.Ng_z);
    const __m512 along_jittered =
        Sum3(_mm512_mul_ps(n_x, direction[0]), _mm512_mul_ps(n_y, direction[1]),
             _mm512_mul_ps(n_z, direction[2]));
    const __m512 along_own =
        Sum3(_mm512_mul_ps(n_x, own[0]), _mm512_mul_ps(n_y, own[1]), _mm512_mul_ps(n_z, own[2]));
    const __m512 ratio = _mm512_maskz_div_ps(_mm512_cmp_ps_mask(along_own, zero, _CMP_NEQ_UQ),
                                             along_jittered, along_own);
    const __m512 s = _mm512_mul_ps(tfar, ratio);
    __m512 p[3];
    for (int e = 0; e < 3; ++e) {
      p[e] = _mm512_sub_ps(
          _mm512_add_ps(_mm512_set1_ps(c.rays.origin[e]), _mm512_mul_ps(s, own[e])), field[6 + e]);
    }
    const __m512 local_x = Sum3(_mm512_mul_ps(field[0], p[0]), _mm512_mul_ps(field[1], p[1]),
                                _mm512_mul_ps(field[2], p[2]));
    const __m512 local_y = Sum3(_mm512_mul_ps(field[3], p[0]), _mm512_mul_ps(field[4], p[1]),
                                _mm512_mul_ps(field[5], p[2]));
    const __m512 slack = _mm512_set1_ps(1e-4f);  // m, float rounding at the border
    const __m512 minus_slack = _mm512_set1_ps(-1e-4f);
    __mmask16 keep = hits;
    keep &= _mm512_cmp_ps_mask(ratio, _mm512_set1_ps(0.5f), _CMP_GT_OS);
    keep &= _mm512_cmp_ps_mask(ratio, _mm512_set1_ps(2.0f), _CMP_LT_OS);
    keep &= _mm512_cmp_ps_mask(local_x, minus_slack, _CMP_GE_OS);
    keep &= _mm512_cmp_ps_mask(local_x, _mm512_add_ps(field[9], slack), _CMP_LE_OS);
    keep &= _mm512_cmp_ps_mask(local_y, minus_slack, _CMP_GE_OS);
    keep &= _mm512_cmp_ps_mask(local_y, _mm512_add_ps(field[10], slack), _CMP_LE_OS);
    tfar = _mm512_mask_mov_ps(tfar, keep, s);
  }
  // k = round(s (b f / z + noise)); level 0 (invalid) for misses and out of range.
  const __m512 scaled = _mm512_add_ps(_mm512_div_ps(_mm512_set1_ps(c.steps_bf), tfar), noise);
  const __mmask16 in_range = hits & _mm512_cmp_ps_mask(scaled, _mm512_set1_ps(0.5f), _CMP_GT_OQ) &
                             _mm512_cmp_ps_mask(scaled, _mm512_set1_ps(c.max_scaled), _CMP_LT_OQ);
  const __m512i level = _mm512_maskz_mov_epi32(
      in_range, _mm512_cvttps_epi32(_mm512_add_ps(scaled, _mm512_set1_ps(0.5f))));
  StoreRows16(_mm512_i32gather_epi32(level, c.mm_of_level, 4), c.width, u0, v0, c.depth_out);
  if (c.raw_out != nullptr) {
    StoreRows16(_mm512_i32gather_epi32(level, c.raw_of_level, 4), c.width, u0, v0, c.raw_out);
  }
  if (c.mask_out != nullptr) {
    // Target mask from the surface hit, whatever the depth's validity.
    const __m512i target = _mm512_mask_i32gather_epi32(_mm512_setzero_si512(), hits, geometry,
                                                       c.target_of_geometry, 4);
    StoreRows8(target, c.width, u0, v0, c.mask_out);
  }
}

__attribute__((target("avx512f"))) void CastBareTileAvx512(const TileRays& rays, RTCScene scene,
                                                           RTCIntersectContext* context,
                                                           RTCRayHit16* rayhit, int* valid, int u0,
                                                           int v0, int width, float* distances) {
  __m512 direction[3];
  const __m512 zero = _mm512_setzero_ps();
  FillTile(rays, u0, v0, zero, zero, rayhit, valid, direction);
  rtcIntersect16(valid, scene, context, rayhit);
  alignas(64) float tfar[16];
  _mm512_store_ps(tfar, _mm512_load_ps(rayhit->ray.tfar));
  for (int row = 0; row < 4; ++row) {
    std::memcpy(distances + static_cast<std::size_t>(v0 + row) * width + u0,
                tfar + static_cast<std::ptrdiff_t>(4 * row), 4 * sizeof(float));
  }
}

}  // namespace lkcalib::sim::internal
