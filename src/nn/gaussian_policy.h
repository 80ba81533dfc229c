#pragma once
// PPO's actor-critic: an actor MLP giving a Gaussian mean, a state-independent log-std vector,
// and a separate critic MLP giving the state value (CleanRL / SB3 continuous-action layout).
//
// The policy holds the parameters; buffers live in a PolicyScratch (one observation, rollouts)
// or a PolicyWorkspace (minibatches, updates) that the caller owns, one per thread.
#include <cstdint>
#include <span>
#include <vector>

#include "core/rng.h"
#include "nn/mlp.h"
#include "nn/policy_params.h"

namespace erl2d::nn {

// How a policy is built. Defaults are the PPO reference of docs/ppo.md ("The reference").
struct PolicyDef {
  std::vector<int> hidden{64, 64};           // hidden widths, shared by actor and critic
  double hidden_gain = 1.4142135623730951;   // orthogonal gain of hidden layers, sqrt(2)
  double actor_head_gain = 0.01;             // orthogonal gain of the mean's output layer
  double critic_head_gain = 1.0;             // orthogonal gain of the value's output layer
  float log_std_init = 0.0f;                 // initial log std of every action dimension (sigma = 1)
};

// Buffers for one observation at a time.
struct PolicyScratch {
  MlpScratch<float> actor;   // actor hidden activations
  MlpScratch<float> critic;  // critic hidden activations
  VectorT<float> mean;       // act_dim: the last act()'s Gaussian mean
};

// Buffers for minibatches (capacity grows on demand).
struct PolicyWorkspace {
  MlpWorkspace<float> actor;   // actor activations and deltas
  MlpWorkspace<float> critic;  // critic activations and deltas
};

// What act() returns besides the action.
struct PolicyStep {
  float log_prob = 0;  // log density of the raw (unclipped) action under the current policy
  float value = 0;     // critic's estimate V(obs)
};

class GaussianPolicy {
 public:
  // Weights drawn from init (Purpose::kPolicyInit, keyed by the caller): the actor's layers
  // input side first, then the critic's. Throws std::invalid_argument on bad sizes.
  GaussianPolicy(int obs_dim, int act_dim, Stream& init, const PolicyDef& def = {});

  int obs_dim() const { return actor_.in_dim(); }
  int act_dim() const { return actor_.out_dim(); }
  const Mlp<float>& actor() const { return actor_; }
  const Mlp<float>& critic() const { return critic_; }
  PolicyParams& params() { return params_; }
  const PolicyParams& params() const { return params_; }
  PolicyGradients zero_gradients() const;  // zeros shaped like params()
  PolicyScratch make_scratch() const;
  PolicyWorkspace make_workspace(int capacity = 64) const;

  // --- one observation (rollouts); nothing allocates ---
  void mean(std::span<const float> obs, std::span<float> mu, PolicyScratch& s) const;
  float value(std::span<const float> obs, PolicyScratch& s) const;
  // Mean, then action = mean + exp(log_std) * normal (act_dim draws from rng), its log_prob,
  // and the value. The mean is left in s.mean.
  PolicyStep act(std::span<const float> obs, Stream& rng, std::span<float> action, PolicyScratch& s) const;
  // action = mu + exp(log_std) * normal (see diag_gaussian.h for every formula below).
  void sample(std::span<const float> mu, Stream& rng, std::span<float> action) const;
  float log_prob(std::span<const float> mu, std::span<const float> action) const;
  float entropy() const;  // its gradient w.r.t. each log_std is 1
  // dlog_prob/dmu and dlog_prob/dlog_std of one sample (act_dim each).
  void log_prob_grad(std::span<const float> mu, std::span<const float> action, std::span<float> d_mu,
                     std::span<float> d_log_std) const;

  // --- minibatches (updates), one sample per column; views valid until ws is reused ---
  Eigen::Ref<const MatrixT<float>> mean_batch(const Eigen::Ref<const MatrixT<float>>& obs, PolicyWorkspace& ws) const;
  Eigen::Ref<const MatrixT<float>> value_batch(const Eigen::Ref<const MatrixT<float>>& obs, PolicyWorkspace& ws) const;
  // After mean_batch: d_mean = dLoss/dmean (act_dim x batch) -> g.actor (overwritten).
  void actor_backward(const Eigen::Ref<const MatrixT<float>>& d_mean, PolicyWorkspace& ws, PolicyGradients& g) const;
  // After value_batch: d_value = dLoss/dvalue (1 x batch) -> g.critic (overwritten).
  void critic_backward(const Eigen::Ref<const MatrixT<float>>& d_value, PolicyWorkspace& ws, PolicyGradients& g) const;

  // Hash of every parameter bit (actor, log_std, critic; see param_hash.h).
  std::uint64_t hash() const;

 private:
  Mlp<float> actor_;     // obs -> hidden -> act
  Mlp<float> critic_;    // obs -> hidden -> 1
  PolicyParams params_;  // weights, biases, log_std
};

}  // namespace erl2d::nn
