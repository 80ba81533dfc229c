#pragma once
// The parameters of an MLP, and the same shape reused for its gradients and optimiser moments.
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include "nn/tensor.h"

namespace erl2d::nn {

// One dense layer y = W x + b.
template <class T>
struct Linear {
  MatrixT<T> weight;  // out x in, column-major (torch's nn.Linear layout)
  VectorT<T> bias;    // out
};

// Every layer of an MLP, input side first. Used for parameters, gradients and Adam moments.
template <class T>
struct MlpParams {
  std::vector<Linear<T>> layers;  // layers[l] maps width sizes[l] to sizes[l+1]
};

template <class T>
using MlpGradients = MlpParams<T>;  // dLoss/dparameter, shaped like the parameters

template <class P>
inline constexpr bool kIsMlpParams = false;
template <class T>
inline constexpr bool kIsMlpParams<MlpParams<T>> = true;
template <class P>
concept MlpParamsLike = kIsMlpParams<std::remove_cvref_t<P>>;

// Calls f(t0, t1, ...) once per tensor, where t_a is a flat span of the a-th argument's tensor,
// in the fixed order layer 0 weight, layer 0 bias, layer 1 weight, ... All arguments must have
// the same shapes (checked). This order is the one hashing, serialisation, gradient clipping and
// Adam use, so it must never change.
template <class F, MlpParamsLike P0, class... P>
void for_each_tensor(F&& f, P0&& p0, P&&... p) {
  const std::size_t n = p0.layers.size();
  if (((p.layers.size() != n) || ...)) throw std::invalid_argument("nn: MLP parameter sets differ in depth");
  for (std::size_t l = 0; l < n; ++l) {
    const auto& w = p0.layers[l].weight;
    const auto& b = p0.layers[l].bias;
    if (((p.layers[l].weight.rows() != w.rows() || p.layers[l].weight.cols() != w.cols() ||
          p.layers[l].bias.size() != b.size()) ||
         ...))
      throw std::invalid_argument("nn: MLP parameter sets differ in shape");
    f(flat(p0.layers[l].weight), flat(p.layers[l].weight)...);
    f(flat(p0.layers[l].bias), flat(p.layers[l].bias)...);
  }
}

}  // namespace erl2d::nn
