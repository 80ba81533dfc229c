#include "nn/batched_tanh.h"

#include <cmath>

#include "core/det_math.h"
#include "nn/simd/kernel_table.h"
#include "nn/simd/tanh_coefficients.h"

namespace erl2d::nn {
namespace {

// Why not det::tanh (SLEEF): a hidden layer of 64 costs 64 tanh per sample and the actor plus
// critic 256, which made tanh most of an update's time (~46 ns each portable, ~12 ns SSE2).
// A rational function needs 13 multiplies/adds and one divide (~1.5 ns per lane in SSE2). The
// float array form is dispatched (src/nn/simd/kernel_bodies.h), every lane the operations of
// rational_tanh below in the same order, with the same constants (simd/tanh_coefficients.h).
using namespace tanh_coef;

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

void tanh_inplace(float* v, std::size_t n) { simd::kernels().tanh(v, n); }

void tanh_inplace(double* x, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) x[i] = det::tanh(x[i]);
}

}  // namespace erl2d::nn
