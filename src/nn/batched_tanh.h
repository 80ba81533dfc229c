#pragma once
// tanh over a contiguous array, in place: the hidden-layer activation of every MLP.
//
// Float: erl2d's own rational approximation (below), made of +, *, / only, so it is exact
// IEEE arithmetic with one fixed order and gives the same bits on every x86-64 CPU without any
// library. Double (finite-difference checks only): det::tanh.
#include <cstddef>

namespace erl2d::nn {

// tanh(x) ~ x P(x^2) / Q(x^2) with x clamped to +-7.90531110763549805, and x itself for
// |x| < 0.0004. Coefficients: the minimax fit Eigen 3.4 uses for float tanh (its non-FMA
// clamp); within 7 ulp of det::tanh over the float range (tests/nn/test_batched_tanh.cpp).
// NaN propagates. The vector paths (SSE2, AVX2, AVX-512F; nn/isa.h) evaluate each lane with the
// same operations in the same order, so they equal this function bit for bit.
float rational_tanh(float x);

void tanh_inplace(float* x, std::size_t n);
void tanh_inplace(double* x, std::size_t n);

}  // namespace erl2d::nn
