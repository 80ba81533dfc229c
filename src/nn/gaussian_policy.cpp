#include "nn/gaussian_policy.h"

#include <stdexcept>

#include "nn/diag_gaussian.h"
#include "nn/eigen_setup.h"
#include "nn/param_hash.h"
#include "nn/zeros_like.h"

namespace erl2d::nn {
namespace {

std::vector<int> widths(int in, const std::vector<int>& hidden, int out) {
  if (in < 1 || out < 1) throw std::invalid_argument("nn::GaussianPolicy: obs_dim and act_dim must be >= 1");
  std::vector<int> w{in};
  w.insert(w.end(), hidden.begin(), hidden.end());
  w.push_back(out);
  return w;
}

}  // namespace

GaussianPolicy::GaussianPolicy(int obs_dim, int act_dim, Stream& init, const PolicyDef& def)
    : actor_(widths(obs_dim, def.hidden, act_dim)), critic_(widths(obs_dim, def.hidden, 1)) {
  init_eigen();
  actor_.init_orthogonal(params_.actor, init, def.hidden_gain, def.actor_head_gain);
  params_.log_std = VectorT<float>::Constant(act_dim, def.log_std_init);
  critic_.init_orthogonal(params_.critic, init, def.hidden_gain, def.critic_head_gain);
}

PolicyGradients GaussianPolicy::zero_gradients() const { return zeros_like(params_); }

PolicyScratch GaussianPolicy::make_scratch() const {
  return PolicyScratch{actor_.make_scratch(), critic_.make_scratch(), VectorT<float>::Zero(act_dim())};
}

PolicyWorkspace GaussianPolicy::make_workspace(int capacity) const {
  return PolicyWorkspace{actor_.make_workspace(capacity), critic_.make_workspace(capacity)};
}

void GaussianPolicy::mean(std::span<const float> obs, std::span<float> mu, PolicyScratch& s) const {
  actor_.forward_one(params_.actor, obs, mu, s.actor);
}

float GaussianPolicy::value(std::span<const float> obs, PolicyScratch& s) const {
  float v = 0;
  critic_.forward_one(params_.critic, obs, std::span<float>(&v, 1), s.critic);
  return v;
}

PolicyStep GaussianPolicy::act(std::span<const float> obs, Stream& rng, std::span<float> action,
                               PolicyScratch& s) const {
  if (s.mean.size() != act_dim()) throw std::invalid_argument("nn::GaussianPolicy::act: scratch made for another policy");
  const std::span<float> mu = flat(s.mean);
  mean(obs, mu, s);
  const std::span<const float> log_std = flat(params_.log_std);
  PolicyStep step;
  step.log_prob = gaussian_sample_log_prob(mu, log_std, rng, action);
  step.value = value(obs, s);
  return step;
}

void GaussianPolicy::sample(std::span<const float> mu, Stream& rng, std::span<float> action) const {
  gaussian_sample(mu, flat(params_.log_std), rng, action);
}

void GaussianPolicy::log_prob_grad(std::span<const float> mu, std::span<const float> action, std::span<float> d_mu,
                                   std::span<float> d_log_std) const {
  gaussian_log_prob_grad(mu, flat(params_.log_std), action, d_mu, d_log_std);
}

float GaussianPolicy::log_prob(std::span<const float> mu, std::span<const float> action) const {
  return gaussian_log_prob(mu, flat(params_.log_std), action);
}

float GaussianPolicy::entropy() const { return gaussian_entropy(flat(params_.log_std)); }

Eigen::Ref<const MatrixT<float>> GaussianPolicy::mean_batch(const Eigen::Ref<const MatrixT<float>>& obs,
                                                            PolicyWorkspace& ws) const {
  return actor_.forward(params_.actor, obs, ws.actor);
}

Eigen::Ref<const MatrixT<float>> GaussianPolicy::value_batch(const Eigen::Ref<const MatrixT<float>>& obs,
                                                             PolicyWorkspace& ws) const {
  return critic_.forward(params_.critic, obs, ws.critic);
}

void GaussianPolicy::actor_backward(const Eigen::Ref<const MatrixT<float>>& d_mean, PolicyWorkspace& ws,
                                    PolicyGradients& g) const {
  actor_.backward(params_.actor, d_mean, ws.actor, g.actor);
}

void GaussianPolicy::critic_backward(const Eigen::Ref<const MatrixT<float>>& d_value, PolicyWorkspace& ws,
                                     PolicyGradients& g) const {
  critic_.backward(params_.critic, d_value, ws.critic, g.critic);
}

std::uint64_t GaussianPolicy::hash() const { return hash_params(params_); }

}  // namespace erl2d::nn
