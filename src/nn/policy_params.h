#pragma once
// Everything a GaussianPolicy learns; the same shape holds its gradients and Adam moments.
#include <stdexcept>
#include <type_traits>

#include "nn/mlp_params.h"
#include "nn/tensor.h"

namespace erl2d::nn {

struct PolicyParams {
  MlpParams<float> actor;  // obs -> hidden... -> act: the Gaussian mean
  VectorT<float> log_std;  // act: state-independent log standard deviation (natural log)
  MlpParams<float> critic; // obs -> hidden... -> 1: the state value
};

using PolicyGradients = PolicyParams;  // dLoss/dparameter, shaped like the parameters

template <class P>
concept PolicyParamsLike = std::is_same_v<std::remove_cvref_t<P>, PolicyParams>;

// Calls f(t0, t1, ...) once per tensor (flat spans, one per argument) in the fixed order: the
// actor's tensors (MlpParams order), log_std, the critic's tensors. Never reorder (hashes,
// snapshots and the gradient-norm sum depend on it).
template <class F, PolicyParamsLike P0, class... P>
void for_each_tensor(F&& f, P0&& p0, P&&... p) {
  for_each_tensor(f, p0.actor, p.actor...);
  if (((p.log_std.size() != p0.log_std.size()) || ...))
    throw std::invalid_argument("nn: policy parameter sets differ in action width");
  f(flat(p0.log_std), flat(p.log_std)...);
  for_each_tensor(f, p0.critic, p.critic...);
}

}  // namespace erl2d::nn
