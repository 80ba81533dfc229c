#pragma once
// Thin wrappers over one x86 vector register of floats, for the kernel bodies of kernel_bodies.h.
// Include only from src/nn/simd/kernels_*.cpp: V8 needs AVX2 and V16 AVX-512F code generation,
// which cmake/Determinism.cmake enables for those files alone.
//
// Every operation is one IEEE single-precision operation per lane (add, sub, mul, div, sqrt are
// correctly rounded at every width; min/max/compare/select move bits), so a body written with
// these gives each lane exactly what the scalar code gives that coefficient. No FMA: there is
// deliberately no multiply-add here.
#include <immintrin.h>

#include <cstddef>

namespace erl2d::nn::simd {
namespace {

struct V4 {
  static constexpr int N = 4;
  using R = __m128;
  static R load(const float* p) { return _mm_loadu_ps(p); }
  static void store(float* p, R v) { _mm_storeu_ps(p, v); }
  static R set1(float x) { return _mm_set1_ps(x); }
  static R zero() { return _mm_setzero_ps(); }
  static R add(R a, R b) { return _mm_add_ps(a, b); }
  static R sub(R a, R b) { return _mm_sub_ps(a, b); }
  static R mul(R a, R b) { return _mm_mul_ps(a, b); }
  static R div(R a, R b) { return _mm_div_ps(a, b); }
  static R sqrt(R a) { return _mm_sqrt_ps(a); }
  static R min(R a, R b) { return _mm_min_ps(a, b); }  // b where either is NaN (minps)
  static R max(R a, R b) { return _mm_max_ps(a, b); }  // b where either is NaN (maxps)
  static R abs(R a) { return _mm_and_ps(a, _mm_castsi128_ps(_mm_set1_epi32(0x7FFFFFFF))); }
  // a < b (ordered: false for NaN) ? x : y, per lane.
  static R select_lt(R a, R b, R x, R y) {
    const R m = _mm_cmplt_ps(a, b);
    return _mm_or_ps(_mm_and_ps(m, x), _mm_andnot_ps(m, y));
  }
};

#if defined(__AVX2__)
struct V8 {
  static constexpr int N = 8;
  using R = __m256;
  static R load(const float* p) { return _mm256_loadu_ps(p); }
  static void store(float* p, R v) { _mm256_storeu_ps(p, v); }
  static R set1(float x) { return _mm256_set1_ps(x); }
  static R zero() { return _mm256_setzero_ps(); }
  static R add(R a, R b) { return _mm256_add_ps(a, b); }
  static R sub(R a, R b) { return _mm256_sub_ps(a, b); }
  static R mul(R a, R b) { return _mm256_mul_ps(a, b); }
  static R div(R a, R b) { return _mm256_div_ps(a, b); }
  static R sqrt(R a) { return _mm256_sqrt_ps(a); }
  static R min(R a, R b) { return _mm256_min_ps(a, b); }
  static R max(R a, R b) { return _mm256_max_ps(a, b); }
  static R abs(R a) { return _mm256_and_ps(a, _mm256_castsi256_ps(_mm256_set1_epi32(0x7FFFFFFF))); }
  static R select_lt(R a, R b, R x, R y) { return _mm256_blendv_ps(y, x, _mm256_cmp_ps(a, b, _CMP_LT_OS)); }
};
#endif

#if defined(__AVX512F__)
struct V16 {
  static constexpr int N = 16;
  using R = __m512;
  static R load(const float* p) { return _mm512_loadu_ps(p); }
  static void store(float* p, R v) { _mm512_storeu_ps(p, v); }
  static R set1(float x) { return _mm512_set1_ps(x); }
  static R zero() { return _mm512_setzero_ps(); }
  static R add(R a, R b) { return _mm512_add_ps(a, b); }
  static R sub(R a, R b) { return _mm512_sub_ps(a, b); }
  static R mul(R a, R b) { return _mm512_mul_ps(a, b); }
  static R div(R a, R b) { return _mm512_div_ps(a, b); }
  static R sqrt(R a) { return _mm512_sqrt_ps(a); }
  static R min(R a, R b) { return _mm512_min_ps(a, b); }
  static R max(R a, R b) { return _mm512_max_ps(a, b); }
  static R abs(R a) {
    return _mm512_castsi512_ps(_mm512_and_epi32(_mm512_castps_si512(a), _mm512_set1_epi32(0x7FFFFFFF)));
  }
  static R select_lt(R a, R b, R x, R y) { return _mm512_mask_blend_ps(_mm512_cmp_ps_mask(a, b, _CMP_LT_OS), y, x); }
};
#endif

}  // namespace
}  // namespace erl2d::nn::simd
