#include "nn/batched_tanh.h"

#include <emmintrin.h>

#include <cmath>

#include "core/det_math.h"

namespace erl2d::nn {
namespace {

// Why not det::tanh (SLEEF): a hidden layer of 64 costs 64 tanh per sample and the actor plus
// critic 256, which made tanh most of an update's time (~46 ns each portable, ~12 ns SSE2).
// A rational function needs 13 multiplies/adds and one divide (~1.5 ns per lane in SSE2).
constexpr float kClamp = 7.90531110763549805f;
constexpr float kTiny = 0.0004f;
constexpr float kA1 = 4.89352455891786e-03f, kA3 = 6.37261928875436e-04f, kA5 = 1.48572235717979e-05f,
                kA7 = 5.12229709037114e-08f, kA9 = -8.60467152213735e-11f, kA11 = 2.00018790482477e-13f,
                kA13 = -2.76076847742355e-16f;
constexpr float kB0 = 4.89352518554385e-03f, kB2 = 2.26843463243900e-03f, kB4 = 1.18534705686654e-04f,
                kB6 = 1.19825839466702e-06f;

}  // namespace

float rational_tanh(float a) {
  // min/max written as SSE2's minps/maxps behave (the NaN operand last, so NaN comes through).
  float x = kClamp < a ? kClamp : a;
  x = -kClamp > x ? -kClamp : x;
  const float x2 = x * x;
  float p = x2 * kA13 + kA11;
  p = x2 * p + kA9;
  p = x2 * p + kA7;
  p = x2 * p + kA5;
  p = x2 * p + kA3;
  p = x2 * p + kA1;
  p = x * p;
  float q = x2 * kB6 + kB4;
  q = x2 * q + kB2;
  q = x2 * q + kB0;
  const float r = p / q;
  return std::fabs(a) < kTiny ? a : r;
}

void tanh_inplace(float* v, std::size_t n) {
  const __m128 clamp = _mm_set1_ps(kClamp), neg_clamp = _mm_set1_ps(-kClamp), tiny = _mm_set1_ps(kTiny);
  const __m128 abs_mask = _mm_castsi128_ps(_mm_set1_epi32(0x7FFFFFFF));
  auto madd = [](__m128 a, __m128 b, float c) { return _mm_add_ps(_mm_mul_ps(a, b), _mm_set1_ps(c)); };
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const __m128 a = _mm_loadu_ps(v + i);
    __m128 x = _mm_min_ps(clamp, a);  // minps returns its second operand when one is NaN
    x = _mm_max_ps(neg_clamp, x);
    const __m128 x2 = _mm_mul_ps(x, x);
    __m128 p = madd(x2, _mm_set1_ps(kA13), kA11);
    p = madd(x2, p, kA9);
    p = madd(x2, p, kA7);
    p = madd(x2, p, kA5);
    p = madd(x2, p, kA3);
    p = madd(x2, p, kA1);
    p = _mm_mul_ps(x, p);
    __m128 q = madd(x2, _mm_set1_ps(kB6), kB4);
    q = madd(x2, q, kB2);
    q = madd(x2, q, kB0);
    const __m128 r = _mm_div_ps(p, q);
    const __m128 is_tiny = _mm_cmplt_ps(_mm_and_ps(a, abs_mask), tiny);
    _mm_storeu_ps(v + i, _mm_or_ps(_mm_and_ps(is_tiny, a), _mm_andnot_ps(is_tiny, r)));
  }
  for (; i < n; ++i) v[i] = rational_tanh(v[i]);
}

void tanh_inplace(double* x, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) x[i] = det::tanh(x[i]);
}

}  // namespace erl2d::nn
