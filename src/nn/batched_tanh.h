#pragma once
// tanh over a contiguous array, in place: the hidden-layer activation of every MLP.
#include <cstddef>

namespace erl2d::nn {

// x[i] = det::tanh(x[i]) for i in [0, n). The float overload evaluates four lanes at a time
// with SLEEF's SSE2 build of the same deterministic algorithm; its results are bit-identical to
// det::tanh (checked over all 2^32 floats once, and over a sample in tests/nn).
void tanh_inplace(float* x, std::size_t n);
void tanh_inplace(double* x, std::size_t n);

}  // namespace erl2d::nn
