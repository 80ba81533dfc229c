#pragma once
// Thin wrappers over one vector register of floats, for the kernel bodies of kernel_bodies.h.
// Include only from src/nn/simd/kernels_*.cpp: V8 needs AVX2 and V16 AVX-512F code generation,
// which cmake/Determinism.cmake enables for those files alone.
//
// Every operation is one IEEE single-precision operation per lane (add, sub, mul, div, sqrt are
// correctly rounded at every width; min/max/compare/select move bits), so a body written with
// these gives each lane exactly what the scalar code gives that coefficient. No FMA: there is
// deliberately no multiply-add here.
//
// On aarch64 V4 is a NEON register with the SSE2 V4's semantics, operation for operation
// (kernels_neon.cpp): vmulq then vaddq, never vfmaq/vmlaq (and -ffp-contract=off keeps GCC from
// fusing them), and min/max/select written as compare + bit select, because NEON's own
// vminq/vmaxq return NaN where SSE's minps/maxps return the second operand.
#if defined(__x86_64__)
#include <immintrin.h>
#elif defined(__aarch64__)
#include <arm_neon.h>
#else
#error "nn's kernels have bodies for x86-64 (SSE2, AVX2, AVX-512F) and aarch64 (NEON) only"
#endif

#include <cstddef>

namespace erl2d::nn::simd {
namespace {

#if defined(__x86_64__)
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
#elif defined(__aarch64__)
// The SSE2 V4, lane for lane, in NEON.
struct V4 {
  static constexpr int N = 4;
  using R = float32x4_t;
  static R load(const float* p) { return vld1q_f32(p); }
  static void store(float* p, R v) { vst1q_f32(p, v); }
  static R set1(float x) { return vdupq_n_f32(x); }
  static R zero() { return vdupq_n_f32(0.0f); }
  static R add(R a, R b) { return vaddq_f32(a, b); }
  static R sub(R a, R b) { return vsubq_f32(a, b); }
  static R mul(R a, R b) { return vmulq_f32(a, b); }
  static R div(R a, R b) { return vdivq_f32(a, b); }
  static R sqrt(R a) { return vsqrtq_f32(a); }
  // minps: a < b ? a : b, so b where either is NaN (and b for -0 against +0); vminq_f32 would
  // return NaN. The compare is ordered (false for NaN), as cmpltps.
  static R min(R a, R b) { return vbslq_f32(vcltq_f32(a, b), a, b); }
  // maxps: a > b ? a : b, b where either is NaN.
  static R max(R a, R b) { return vbslq_f32(vcgtq_f32(a, b), a, b); }
  // The sign bit cleared by a bit mask, as andps does (NaN payloads kept).
  static R abs(R a) { return vreinterpretq_f32_u32(vandq_u32(vreinterpretq_u32_f32(a), vdupq_n_u32(0x7FFFFFFFu))); }
  static R select_lt(R a, R b, R x, R y) { return vbslq_f32(vcltq_f32(a, b), x, y); }
};
#endif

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
