// Counter-based random numbers for the sensor models: the draw for (seed, stream, index)
// is a pure function of those three, so a frame rendered on any number of threads, in
// any order, gets the same noise (docs/design.md: byte-identical on 1 or 2 threads).
#pragma once

#include <emmintrin.h>

#include <array>
#include <cmath>
#include <cstdint>

namespace lkcalib::sim {

// SplitMix64 finaliser (Steele, Lea & Flood 2014): a bijective 64-bit mix.
inline std::uint64_t Mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

inline std::uint64_t CounterHash(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  return Mix64(Mix64(seed ^ Mix64(stream)) ^ index);
}

// 32-bit counter hash for per-pixel draws: lowbias32 (C. Wellons' hash prospector), a
// bijective mix cheap enough to vectorise; `key` comes from Mix64 of the seed and stream.
inline std::uint32_t Hash32(std::uint32_t key, std::uint32_t counter) {
  std::uint32_t x = key ^ (counter * 0x9E3779B9u);
  x ^= x >> 16;
  x *= 0x7FEB352Du;
  x ^= x >> 15;
  x *= 0x846CA68Bu;
  x ^= x >> 16;
  return x;
}

// Hash32 of four consecutive counters at once (SSE2), bit-identical to the scalar one.
inline void Hash32x4(std::uint32_t key, std::uint32_t first_counter, std::uint32_t* out) {
  const auto multiply = [](__m128i a, std::uint32_t constant) {
    const __m128i b = _mm_set1_epi32(static_cast<int>(constant));
    const __m128i even = _mm_mul_epu32(a, b);
    const __m128i odd = _mm_mul_epu32(_mm_srli_si128(a, 4), b);
    return _mm_unpacklo_epi32(_mm_shuffle_epi32(even, _MM_SHUFFLE(0, 0, 2, 0)),
                              _mm_shuffle_epi32(odd, _MM_SHUFFLE(0, 0, 2, 0)));
  };
  const __m128i counters =
      _mm_add_epi32(_mm_set1_epi32(static_cast<int>(first_counter)), _mm_set_epi32(3, 2, 1, 0));
  __m128i x = _mm_xor_si128(_mm_set1_epi32(static_cast<int>(key)), multiply(counters, 0x9E3779B9u));
  x = _mm_xor_si128(x, _mm_srli_epi32(x, 16));
  x = multiply(x, 0x7FEB352Du);
  x = _mm_xor_si128(x, _mm_srli_epi32(x, 15));
  x = multiply(x, 0x846CA68Bu);
  x = _mm_xor_si128(x, _mm_srli_epi32(x, 16));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out), x);
}

inline std::uint32_t StreamKey(std::uint64_t seed, std::uint64_t stream) {
  return static_cast<std::uint32_t>(Mix64(seed ^ Mix64(stream)));
}

// Uniform in [0, 1) from the top 53 bits.
inline double ToUniform(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

// Standard normal from 32 random bits by a 4096-entry inverse-CDF table with linear
// interpolation: a few nanoseconds a draw, so per-pixel noise stays cheap next to the
// ray cast (the sensor-model budget of BM_RenderDepthFrame). Tails are cut at the
// table's ends, |x| < 3.7, which the Kinect and laser models do not need beyond.
class FastGaussian {
 public:
  static constexpr int kTableSize = 4096;

  FastGaussian() {
    for (int i = 0; i <= kTableSize; ++i) {
      // Mid-cell probabilities, so the ends stay finite.
      const double p = (i + 0.5) / (kTableSize + 1.0);
      table_[i] = InverseNormalCdf(p);
    }
    for (int i = 0; i < kTableSize; ++i) cells_[i] = InverseNormalCdf((i + 0.5) / kTableSize);
    for (int i = 0; i < 1024; ++i)
      coarse_cells_[i] = static_cast<float>(InverseNormalCdf((i + 0.5) / 1024));
  }

  // The quantiles of 4096 equiprobable cells (12-bit index): one load a draw.
  const double* cells() const { return cells_.data(); }
  // The same with 1024 cells (10-bit index), so that one 32-bit draw can feed three.
  const float* coarse_cells() const { return coarse_cells_.data(); }

  double operator()(std::uint32_t bits) const {
    const double x = bits * (static_cast<double>(kTableSize) / 4294967296.0);
    const int i = static_cast<int>(x);
    const double f = x - i;
    return table_[i] + f * (table_[i + 1] - table_[i]);
  }

  static const FastGaussian& Instance() {
    static const FastGaussian instance;
    return instance;
  }

 private:
  // Acklam's rational approximation refined by one Newton step on erfc: |error| < 1e-12.
  static double InverseNormalCdf(double p) {
    static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                               -2.759285104469687e+02, 1.383577518672690e+02,
                               -3.066479806614716e+01, 2.506628277459239e+00};
    static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                               -1.556989798598866e+02, 6.680131188771972e+01,
                               -1.328068155288572e+01};
    static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                               -2.400758277161838e+00, -2.549732539343734e+00,
                               4.374664141464968e+00,  2.938163982698783e+00};
    static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                               3.754408661907416e+00};
    double x;
    if (p < 0.02425) {
      const double q = std::sqrt(-2 * std::log(p));
      x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
          ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    } else if (p > 1 - 0.02425) {
      const double q = std::sqrt(-2 * std::log(1 - p));
      x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
          ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    } else {
      const double q = p - 0.5;
      const double r = q * q;
      x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
          (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
    }
    const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
    const double u = e * std::sqrt(2 * 3.14159265358979323846) * std::exp(x * x / 2);
    return x - u / (1 + x * u / 2);
  }

  std::array<double, kTableSize + 1> table_{};
  std::array<double, kTableSize> cells_{};
  std::array<float, 1024> coarse_cells_{};
};

}  // namespace lkcalib::sim
