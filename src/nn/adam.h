#pragma once
// Adam (Kingma & Ba) with PyTorch 1.13's update arithmetic, over any parameter set that
// for_each_tensor visits (MlpParams<T>, PolicyParams).
//
// Per coefficient, in the parameters' scalar type, with t = step after increment:
//   m = beta1 * m + (1 - beta1) * g
//   v = beta2 * v + ((1 - beta2) * g) * g
//   p = p + (-lr / (1 - beta1^t)) * (m / (sqrt(v) / sqrt(1 - beta2^t) + eps))
// which is p -= lr * m_hat / (sqrt(v_hat) + eps), m_hat = m/(1-beta1^t), v_hat = v/(1-beta2^t),
// evaluated in the order of torch.optim.Adam's _single_tensor_adam. beta^t are running products
// in double (no pow); the per-step scalars are computed in double and rounded once to T.
#include <cmath>  // std::sqrt only (correctly rounded)
#include <cstdint>
#include <span>

#include "nn/zeros_like.h"

namespace erl2d::nn {

struct AdamDef {
  double lr = 3e-4;      // step size
  double beta1 = 0.9;    // decay of the first-moment average
  double beta2 = 0.999;  // decay of the second-moment average
  double eps = 1e-5;     // added to sqrt(v_hat); 1e-5 as CleanRL/SB3 PPO (torch's default is 1e-8)
};

// The optimiser's complete state, plain data (save and restore it member by member).
template <class P>
struct AdamState {
  P m;                       // first-moment averages, shaped like the parameters
  P v;                       // second-moment averages, shaped like the parameters
  std::uint64_t step = 0;    // updates applied so far
  double beta1_power = 1.0;  // beta1^step, kept as a running product
  double beta2_power = 1.0;  // beta2^step, kept as a running product
};

template <class P>
AdamState<P> make_adam_state(const P& params) {
  return AdamState<P>{zeros_like(params), zeros_like(params), 0, 1.0, 1.0};
}

// The per-step scalars of the update above, each rounded once from double.
struct AdamStepScalars {
  double beta1, one_minus_beta1;  // moment decay and its complement
  double beta2, one_minus_beta2;  // second-moment decay and its complement
  double neg_step_size;           // -lr / (1 - beta1^t)
  double bias_correction2_sqrt;   // sqrt(1 - beta2^t) (std::sqrt, correctly rounded)
  double eps;                     // AdamDef::eps
};

// One tensor's update (float: the dispatched SSE2/AVX2/AVX-512F kernel, nn/isa.h; double: plain
// loops; the same arithmetic).
void adam_update(std::span<float> p, std::span<const float> g, std::span<float> m, std::span<float> v,
                 const AdamStepScalars& k);
void adam_update(std::span<double> p, std::span<const double> g, std::span<double> m, std::span<double> v,
                 const AdamStepScalars& k);

// Advances state by one step and updates params in place from grads.
template <class P>
void adam_step(AdamState<P>& state, const AdamDef& def, P& params, const P& grads) {
  state.step += 1;
  state.beta1_power *= def.beta1;
  state.beta2_power *= def.beta2;
  const AdamStepScalars k{def.beta1,
                          1.0 - def.beta1,
                          def.beta2,
                          1.0 - def.beta2,
                          -(def.lr / (1.0 - state.beta1_power)),
                          std::sqrt(1.0 - state.beta2_power),
                          def.eps};
  for_each_tensor([&k](auto p, auto g, auto m, auto v) { adam_update(p, g, m, v, k); }, params, grads, state.m,
                  state.v);
}

}  // namespace erl2d::nn
