#pragma once
// What the nn tests share: random inputs from a test stream, and the kernel paths this machine
// can run.
#include <cstddef>
#include <vector>

#include "core/rng.h"
#include "nn/isa.h"
#include "nn/tensor.h"

namespace erl2d::nn_test {

// n standard normal draws, as floats.
inline std::vector<float> randoms(Stream& rng, std::size_t n) {
  std::vector<float> v(n);
  for (float& x : v) x = static_cast<float>(rng.normal());
  return v;
}

// rows x cols standard normal draws times `scale`, filled column by column.
template <class T = float>
nn::MatrixT<T> random_matrix(Stream& rng, int rows, int cols, double scale = 1.0) {
  nn::MatrixT<T> m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = static_cast<T>(scale * rng.normal());
  return m;
}

// The kernel paths this machine can run (SSE2 always), narrowest first.
inline std::vector<nn::Isa> runnable_isas() {
  std::vector<nn::Isa> v;
  for (const nn::Isa isa : nn::kAllIsas)
    if (nn::isa_supported(isa)) v.push_back(isa);
  return v;
}

}  // namespace erl2d::nn_test
