#pragma once
// A parameter set of the same shapes, all zero (fresh gradients, fresh Adam moments).
#include <algorithm>

namespace erl2d::nn {

// P is any type for_each_tensor visits (MlpParams<T>, PolicyParams).
template <class P>
P zeros_like(const P& params) {
  P z = params;
  for_each_tensor([](auto t) { std::fill(t.begin(), t.end(), 0); }, z);
  return z;
}

}  // namespace erl2d::nn
