#pragma once
// The PPO loss of one minibatch and its gradient (docs/ppo.md, "The reference"):
//   L = mean_j max(-A_j r_j, -A_j clip(r_j, 1-c, 1+c)) + value_coef * 0.5 mean_j (V_j - R_j)^2
//       - entropy_coef * H,     r_j = exp(log_prob_j - old_log_prob_j)
// Advantages arrive already normalised (when configured). Separate from the learner so the
// gradient can be checked against finite differences of the same function.
#include <span>

#include "nn/gaussian_policy.h"
#include "rl/ppo_params.h"

namespace erl2d::rl {

// One minibatch, one sample per column.
struct Minibatch {
  Eigen::Ref<const nn::MatrixT<float>> obs;      // obs_dim x b, normalised observations
  Eigen::Ref<const nn::MatrixT<float>> actions;  // act_dim x b, raw sampled actions
  std::span<const float> old_log_probs;          // b: log densities when sampled
  std::span<const float> advantages;             // b: (normalised) advantages
  std::span<const float> returns;                // b: critic targets
};

struct LossParts {
  double policy = 0;   // clipped surrogate
  double value = 0;    // 0.5 * mean squared error (before value_coef)
  double entropy = 0;  // policy entropy
  double total = 0;    // policy + value_coef * value - entropy_coef * entropy
  double approx_kl = 0;  // mean (r - 1) - log r
  int clipped = 0;     // samples with r outside [1-c, 1+c]
};

// Buffers for ppo_loss, allocated once per learner.
struct LossScratch {
  std::vector<float> log_probs, d_log_prob, d_log_std;  // b, b, act_dim
  nn::MatrixT<float> d_mean, d_value;                   // act_dim x b, 1 x b
};

// Computes the loss; when grads is given, overwrites it with dL/dparameters.
LossParts ppo_loss(const nn::GaussianPolicy& policy, nn::PolicyWorkspace& ws, const Minibatch& mb,
                   const PpoParams& params, LossScratch& scratch, nn::PolicyGradients* grads);

}  // namespace erl2d::rl
